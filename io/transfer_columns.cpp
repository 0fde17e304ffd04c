// Table-driven HDF5 columns of TransferResult fields (see transfer_columns.hpp).
#include "io/transfer_columns.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "solvers/transfer/transfer_fields.hpp"

namespace robotour {

namespace {

template <class>
inline constexpr bool kUnhandledKind = false;

// The slopes dataset's width: the longest slopes (ColumnOptions::slope_padding).
std::size_t slope_width(const std::vector<TransferResult>& results) {
  std::size_t width = 0;
  for (const TransferResult& r : results) width = std::max(width, static_cast<std::size_t>(r.slopes.size()));
  return width;
}

// Whether the cubic's 2·dof slopes (`size` values) may stand, padded with zeros, in a slopes
// dataset of `width`: the width of the richer path family's parameters of the same joint count,
// whose zero offsets give the cubic itself (hermite_path.hpp).
bool pads_to(std::size_t size, std::size_t width) {
  if (size % 2 != 0 || size == 0) return false;
  const std::size_t dof = size / 2;
  return width % dof == 0 && width / dof > 2 && width / dof <= static_cast<std::size_t>(2 + kMaxInteriorKnots);
}

h5::Shape with_trailing(h5::Shape shape, std::size_t last) {
  shape.push_back(last);
  return shape;
}

void check_length(const std::string& name, std::size_t found, std::size_t expected) {
  if (found != expected)
    throw std::runtime_error(name + " has " + std::to_string(found) + " values, expected " + std::to_string(expected));
}

}  // namespace

void write_transfer_columns(h5::Group& group, const std::vector<TransferResult>& results,
                            const ColumnOptions& options) {
  const std::size_t n = results.size();
  if (!options.status_labels.empty() && options.status_labels.size() != n)
    throw std::invalid_argument("write_transfer_columns: one status label per result expected");
  for_each_transfer_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    // An optional field that no record has is not written: the reader takes it as empty, and a
    // file of results without detours keeps the layout it always had.
    if constexpr (requires(const T& v) { v.size(); }) {
      if (field.optional && std::none_of(results.begin(), results.end(),
                                         [&](const TransferResult& r) { return (r.*field.member).size() != 0; }))
        return;
    }
    h5::Dataset written = [&] {
      if constexpr (std::is_same_v<T, double>) {
        std::vector<double> column(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = results[i].*field.member;
        return group.write(field.name, column, options.shape);
      } else if constexpr (std::is_same_v<T, int>) {
        std::vector<std::int32_t> column(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = results[i].*field.member;
        return group.write(field.name, column, options.shape);
      } else if constexpr (std::is_same_v<T, JointVec>) {
        // Always NaN-padded: a row of NaN is a record without the value. One value per joint: half
        // the cubic's slopes (a richer path's parameters are longer, hence the cap).
        const std::size_t width = std::min(slope_width(results) / 2, static_cast<std::size_t>(kMaxDof));
        std::vector<double> column(width * n, std::numeric_limits<double>::quiet_NaN());
        for (std::size_t i = 0; i < n; ++i) {
          const JointVec& v = results[i].*field.member;
          if (static_cast<std::size_t>(v.size()) > width)
            throw std::invalid_argument(std::string("write_transfer_columns: ") + field.name + " wider than the slopes");
          std::copy(v.begin(), v.end(), column.begin() + static_cast<std::ptrdiff_t>(width * i));
        }
        return group.write(field.name, column, with_trailing(options.shape, width));
      } else if constexpr (std::is_same_v<T, TransferSlopes>) {
        const std::size_t width = slope_width(results);
        const bool nan = options.slope_padding == ColumnOptions::SlopePadding::nan || field.optional;
        for (const TransferResult& r : results)
          if (!nan && r.slopes.size() != 0 && static_cast<std::size_t>(r.slopes.size()) != width &&
              !pads_to(static_cast<std::size_t>(r.slopes.size()), width))
            throw std::invalid_argument("write_transfer_columns: results of robots with different joint counts");
        std::vector<double> column(width * n, nan ? std::numeric_limits<double>::quiet_NaN() : 0.0);
        for (std::size_t i = 0; i < n; ++i) {
          const TransferSlopes& v = results[i].*field.member;
          if (static_cast<std::size_t>(v.size()) > width)
            throw std::invalid_argument(std::string("write_transfer_columns: ") + field.name + " wider than the slopes");
          std::copy(v.begin(), v.end(), column.begin() + static_cast<std::ptrdiff_t>(width * i));
        }
        return group.write(field.name, column, with_trailing(options.shape, width));
      } else if constexpr (std::is_same_v<T, std::string>) {
        std::vector<std::string> column(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = results[i].*field.member;
        return group.write(field.name, column, options.shape);
      } else if constexpr (std::is_same_v<T, TransferStatus>) {
        if (options.status == StatusEncoding::names) {
          std::vector<std::string> column = options.status_labels;
          if (column.empty())
            for (const TransferResult& r : results) column.emplace_back(to_string(r.*field.member));
          return group.write(field.name, column, options.shape);
        }
        std::vector<std::string> names;
        for (TransferStatus s : kAllTransferStatuses) {
          if (static_cast<std::size_t>(s) != names.size())
            throw std::logic_error("TransferStatus values must be 0, 1, 2, ... for the status codes");
          names.emplace_back(to_string(s));
        }
        group.write(std::string(field.name) + "_names", names);
        std::vector<std::int8_t> column(n);
        for (std::size_t i = 0; i < n; ++i) column[i] = static_cast<std::int8_t>(results[i].*field.member);
        return group.write(field.name, column, options.shape);
      } else {
        static_assert(kUnhandledKind<T>, "write_transfer_columns: a TransferResult field of a new kind");
      }
    }();
    if (options.describe) {
      written.set_attribute("unit", field.unit);
      written.set_attribute("description", field.description);
    }
  });
}

std::vector<TransferResult> read_transfer_columns(const h5::Group& group, std::size_t n, StatusEncoding status) {
  std::vector<TransferResult> results(n);
  for_each_transfer_field([&](const auto& field) {
    using T = typename std::decay_t<decltype(field)>::type;
    const std::string name = field.name;
    if (!group.has(name)) {
      if (field.optional) return;
      throw std::runtime_error("dataset " + name + " is missing");
    }
    if constexpr (std::is_same_v<T, double>) {
      const std::vector<double> column = group.read_double(name).data;
      check_length(name, column.size(), n);
      for (std::size_t i = 0; i < n; ++i) results[i].*field.member = column[i];
    } else if constexpr (std::is_same_v<T, int>) {
      const std::vector<std::int32_t> column = group.read_int(name).data;
      check_length(name, column.size(), n);
      for (std::size_t i = 0; i < n; ++i) results[i].*field.member = column[i];
    } else if constexpr (std::is_same_v<T, JointVec>) {
      const std::vector<double> column = group.read_double(name).data;
      const std::size_t width = n == 0 ? 0 : column.size() / n;
      if (width > static_cast<std::size_t>(kMaxDof))
        throw std::runtime_error(name + " has " + std::to_string(width) + " values per transfer, expected one per joint (at most " +
                                 std::to_string(kMaxDof) + ")");
      check_length(name, column.size(), width * n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto first = column.begin() + static_cast<std::ptrdiff_t>(width * i);
        std::size_t count = width;
        while (count > 0 && std::isnan(first[static_cast<std::ptrdiff_t>(count) - 1])) --count;
        JointVec& v = results[i].*field.member;
        v.resize(static_cast<Eigen::Index>(count));
        std::copy_n(first, count, v.begin());
      }
    } else if constexpr (std::is_same_v<T, TransferSlopes>) {
      const std::vector<double> column = group.read_double(name).data;
      const std::size_t width = n == 0 ? 0 : column.size() / n;
      if (n > 0 && width > static_cast<std::size_t>(kMaxSlopes))
        throw std::runtime_error(name + " has " + std::to_string(width) + " values per transfer, expected at most " +
                                 std::to_string(kMaxSlopes) + " (2 per joint, more for a refined path)");
      check_length(name, column.size(), width * n);
      for (std::size_t i = 0; i < n; ++i) {
        const auto first = column.begin() + static_cast<std::ptrdiff_t>(width * i);
        std::size_t count = width;  // NaN padding (a record of fewer joints) is stripped
        while (count > 0 && std::isnan(first[static_cast<std::ptrdiff_t>(count) - 1])) --count;
        count = std::min(width, count + count % 2);  // a cubic's 2·dof; a refined path's may be odd
        TransferSlopes& v = results[i].*field.member;
        v.resize(static_cast<Eigen::Index>(count));
        std::copy_n(first, count, v.begin());
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::vector<std::string> column = group.read_string(name).data;
      check_length(name, column.size(), n);
      for (std::size_t i = 0; i < n; ++i) results[i].*field.member = std::move(column[i]);
    } else if constexpr (std::is_same_v<T, TransferStatus>) {
      auto parse = [&](const std::string& label) {
        try {
          return transfer_status_from_string(label);
        } catch (const std::invalid_argument&) {
          throw std::runtime_error(name + " holds the unknown transfer status '" + label + "'");
        }
      };
      if (status == StatusEncoding::names) {
        const std::vector<std::string> column = group.read_string(name).data;
        check_length(name, column.size(), n);
        for (std::size_t i = 0; i < n; ++i) results[i].*field.member = parse(column[i]);
      } else {
        // The file's own code → name list, so a reordered enum still reads old files correctly.
        std::vector<TransferStatus> of_code;
        for (const std::string& label : group.read_string(name + "_names").data) of_code.push_back(parse(label));
        const std::vector<std::int8_t> column = group.read_int8(name).data;
        check_length(name, column.size(), n);
        for (std::size_t i = 0; i < n; ++i) {
          if (column[i] < 0 || static_cast<std::size_t>(column[i]) >= of_code.size())
            throw std::runtime_error(name + " code out of range");
          results[i].*field.member = of_code[static_cast<std::size_t>(column[i])];
        }
      }
    } else {
      static_assert(kUnhandledKind<T>, "read_transfer_columns: a TransferResult field of a new kind");
    }
  });
  return results;
}

}  // namespace robotour
