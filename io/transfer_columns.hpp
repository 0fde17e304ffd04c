#pragma once
// TransferResults as HDF5 columns: one dataset per field of kTransferResultFields
// (solvers/transfer/transfer_fields.hpp), named as the field, all of one leading shape — {n} for
// the cache's record list, {k, k} for the dense matrix of results.h5, {nnz} for a sparse layout.
// Kinds map as: double → float64, int → int32, slopes → float64 with a trailing dimension 6,
// message → str, status → int8 codes + a `status_names` str list (StatusEncoding::codes, compact)
// or str names (StatusEncoding::names, what results.h5 readers expect).
#include <cstddef>
#include <string>
#include <vector>

#include "io/hdf5_util.hpp"
#include "solvers/transfer/transfer_types.hpp"

namespace robotour {

enum class StatusEncoding { codes, names };

struct ColumnOptions {
  h5::Shape shape;  // leading shape; its element product must equal the number of results
  StatusEncoding status = StatusEncoding::codes;
  // names only: one label per result written instead of to_string(status) (results.h5 labels
  // unsolved cells "missing"); empty: the statuses' own names.
  std::vector<std::string> status_labels;
  bool describe = false;  // give every dataset `unit` and `description` attributes
  // The slopes dataset is as wide as the most joints among the results (2 per joint); shorter
  // slopes are padded with zeros (one robot, e.g. results.h5's unsolved cells, as before) or with
  // NaN, which the reader strips again (the cache, whose merged files hold several robots).
  enum class SlopePadding { zeros, nan } slope_padding = SlopePadding::zeros;
};

void write_transfer_columns(h5::Group& group, const std::vector<TransferResult>& results, const ColumnOptions& options);

// Reads `n` results written by write_transfer_columns. Throws std::runtime_error naming the
// dataset for a missing dataset, a wrong length or an unknown status.
std::vector<TransferResult> read_transfer_columns(const h5::Group& group, std::size_t n, StatusEncoding status);

}  // namespace robotour
