// Reader of task point CSV files; every error names the file and the line.
#include "io/points_csv.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>

#include "io/input_error.hpp"

namespace robotour {

namespace {

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n\v\f";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}


const std::vector<std::string> kPointColumns{"x", "y", "z"};
const std::vector<std::string> kPointNormalColumns{"x", "y", "z", "nx", "ny", "nz"};

// The cells of one row as finite numbers; errors name the column.
std::vector<double> parse_row(const std::string& path, const std::string& where, const std::vector<std::string>& cells,
                              const std::vector<std::string>& columns) {
  std::vector<double> values(cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::string& cell = cells[k];
    double v = 0;
    const char* first = cell.data();
    if (!cell.empty() && cell.front() == '+') ++first;  // from_chars rejects a leading '+'
    const auto [end, ec] = std::from_chars(first, cell.data() + cell.size(), v);
    if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size())
      throw InputError(path, where, "column " + columns[k] + ": expected a number, found '" + cell + "'");
    if (!std::isfinite(v))
      throw InputError(path, where, "column " + columns[k] + ": expected a finite number, found '" + cell + "'");
    values[k] = v;
  }
  return values;
}

}  // namespace

TaskPointsCsv read_task_points_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", std::string("cannot open the point file: ") + std::strerror(errno));
  TaskPointsCsv out;
  const std::vector<std::string>* columns = nullptr;  // set by the header
  std::string raw;
  for (int line_no = 1; std::getline(in, raw); ++line_no) {
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_no);
    const std::vector<std::string> cells = split_commas(line);
    if (!columns) {
      if (cells == kPointColumns) columns = &kPointColumns;
      else if (cells == kPointNormalColumns) columns = &kPointNormalColumns;
      else throw InputError(path, where, "expected the header 'x,y,z' or 'x,y,z,nx,ny,nz', found '" + line + "'");
      continue;
    }
    const bool with_normals = columns == &kPointNormalColumns;
    if (cells.size() != columns->size())
      throw InputError(path, where,
                       "expected " + std::to_string(columns->size()) + " columns (" +
                           (with_normals ? "x,y,z,nx,ny,nz" : "x,y,z") + "), found " + std::to_string(cells.size()) +
                           ": '" + line + "'");
    const std::vector<double> v = parse_row(path, where, cells, *columns);
    out.points.emplace_back(v[0], v[1], v[2]);
    if (with_normals) {
      const Vec3 n(v[3], v[4], v[5]);
      const std::string problem = surface_normal_problem(n, cells[3] + ", " + cells[4] + ", " + cells[5]);
      if (!problem.empty()) throw InputError(path, where, "columns nx,ny,nz: " + problem);
      out.normals.push_back(unit_surface_normal(n));
    }
  }
  if (!columns) throw InputError(path, "line 1", "expected the header 'x,y,z' or 'x,y,z,nx,ny,nz', found an empty file");
  return out;
}

std::string surface_normal_problem(const Vec3& n, const std::string& text) {
  if (!(n.cwiseAbs().maxCoeff() > 0)) return "expected a nonzero surface normal, found (" + text + ")";
  return {};
}

Vec3 unit_surface_normal(const Vec3& n) {
  // Only a direction: any nonzero length will do. Scaling by the largest entry first keeps the
  // norm of huge (1e200) or tiny (1e-300) finite entries from overflowing or underflowing.
  return (n / n.cwiseAbs().maxCoeff()).normalized();
}

std::vector<Vec3> read_points_csv(const std::string& path) { return read_task_points_csv(path).points; }

}  // namespace robotour
