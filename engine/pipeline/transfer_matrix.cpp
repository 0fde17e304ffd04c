// Slot lookup of both matrix layouts and the growth of the sparse one.
#include "engine/pipeline/transfer_matrix.hpp"

#include <algorithm>

namespace robotour {

namespace {

// Builds row_start/column of `pairs` (sorted and unique on return).
void build_rows(int k, std::vector<ConfigPair>& pairs, std::vector<std::size_t>& row_start, std::vector<int>& column) {
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  row_start.assign(static_cast<std::size_t>(k) + 1, 0);
  for (const ConfigPair& p : pairs) ++row_start[static_cast<std::size_t>(p.first) + 1];
  for (std::size_t a = 0; a < static_cast<std::size_t>(k); ++a) row_start[a + 1] += row_start[a];
  column.resize(pairs.size());
  for (std::size_t s = 0; s < pairs.size(); ++s) column[s] = pairs[s].second;
}

}  // namespace

TransferMatrix TransferMatrix::sparse(int k, std::vector<ConfigPair> pairs) {
  TransferMatrix m;
  m.size = k;
  build_rows(k, pairs, m.row_start, m.column);
  m.results.assign(pairs.size(), TransferResult{});
  m.solved.assign(pairs.size(), 0);
  m.from_cache.assign(pairs.size(), 0);
  m.on_demand.assign(pairs.size(), 0);
  return m;
}

std::size_t TransferMatrix::index(int a, int b) const {
  if (!is_sparse()) return static_cast<std::size_t>(a) * static_cast<std::size_t>(size) + static_cast<std::size_t>(b);
  const auto first = column.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(a)]);
  const auto last = column.begin() + static_cast<std::ptrdiff_t>(row_start[static_cast<std::size_t>(a) + 1]);
  const auto it = std::lower_bound(first, last, b);
  return it != last && *it == b ? static_cast<std::size_t>(it - column.begin()) : npos;
}

ConfigPair TransferMatrix::pair_of(std::size_t slot) const {
  if (!is_sparse()) return {static_cast<int>(slot / static_cast<std::size_t>(size)), static_cast<int>(slot % static_cast<std::size_t>(size))};
  const auto row = std::upper_bound(row_start.begin(), row_start.end(), slot) - row_start.begin() - 1;
  return {static_cast<int>(row), column[slot]};
}

std::size_t TransferMatrix::add_pairs(const std::vector<ConfigPair>& pairs) {
  std::vector<ConfigPair> fresh;
  for (const ConfigPair& p : pairs)
    if (!contains(p.first, p.second)) fresh.push_back(p);
  std::sort(fresh.begin(), fresh.end());
  fresh.erase(std::unique(fresh.begin(), fresh.end()), fresh.end());
  if (fresh.empty()) return 0;
  std::vector<ConfigPair> all;
  all.reserve(slots() + fresh.size());
  for (std::size_t s = 0; s < slots(); ++s) all.push_back(pair_of(s));
  all.insert(all.end(), fresh.begin(), fresh.end());
  TransferMatrix grown = sparse(size, all);
  for (std::size_t s = 0; s < slots(); ++s) {
    const auto [a, b] = pair_of(s);
    const std::size_t t = grown.index(a, b);
    grown.results[t] = std::move(results[s]);
    grown.solved[t] = solved[s];
    grown.from_cache[t] = from_cache[s];
    grown.on_demand[t] = on_demand[s];
  }
  for (const ConfigPair& p : fresh) grown.on_demand[grown.index(p.first, p.second)] = 1;
  *this = std::move(grown);
  return fresh.size();
}

}  // namespace robotour
