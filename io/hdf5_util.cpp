// Implementation of the HDF5 RAII wrappers: every C call is checked, and a failure is turned
// into h5::Error with the innermost message of the HDF5 error stack.
#include "io/hdf5_util.hpp"

#include <hdf5.h>

#include <cerrno>
#include <cstring>
#include <system_error>
#include <type_traits>
#include <utility>

namespace robotour::h5 {

static_assert(std::is_same_v<::hid_t, robotour::h5::hid_t>, "hid_t must be a 64-bit integer (HDF5 >= 1.10)");
static_assert(std::is_same_v<::herr_t, int>, "herr_t must be int");

namespace {}  // namespace

// HDF5 keeps one error stack per thread (thread-safe build), so the automatic printing is turned
// off once per thread: errors are reported by exceptions.
void silence_error_stack() {
  thread_local const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

namespace {

herr_t keep_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err->desc) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

[[noreturn]] void fail(const std::string& what) {
  silence_error_stack();
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, keep_innermost, &detail);
  H5Eclear2(H5E_DEFAULT);
  throw Error(detail.empty() ? what : what + " (" + detail + ")");
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}

void check_status(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

std::string join(const std::string& parent, const std::string& child) {
  if (parent.empty() || parent == "/") return "/" + child;
  return parent + "/" + child;
}

template <class T>
hid_t memory_type();
template <>
hid_t memory_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t memory_type<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <>
hid_t memory_type<std::int8_t>() {
  return H5T_NATIVE_INT8;
}
template <>
hid_t memory_type<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}

// Stored little-endian IEEE/two's complement, whatever the host, so files are portable.
template <class T>
hid_t file_type();
template <>
hid_t file_type<double>() {
  return H5T_IEEE_F64LE;
}
template <>
hid_t file_type<std::int32_t>() {
  return H5T_STD_I32LE;
}
template <>
hid_t file_type<std::int8_t>() {
  return H5T_STD_I8LE;
}
template <>
hid_t file_type<std::uint64_t>() {
  return H5T_STD_U64LE;
}

// Variable-length UTF-8 strings: what h5py reads back as str.
Handle string_type() {
  Handle t(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
  check_status(H5Tset_size(t.id(), H5T_VARIABLE), "H5Tset_size");
  check_status(H5Tset_cset(t.id(), H5T_CSET_UTF8), "H5Tset_cset");
  return t;
}

Handle dataspace(const Shape& shape, std::size_t count, const std::string& what) {
  std::vector<hsize_t> dims;
  std::size_t product = 1;
  if (shape.empty()) {
    dims.push_back(count);
  } else {
    for (std::size_t d : shape) {
      dims.push_back(d);
      product *= d;
    }
    if (product != count)
      throw Error(what + ": shape holds " + std::to_string(product) + " elements, data has " +
                  std::to_string(count));
  }
  return Handle(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), what), H5Sclose);
}

Shape space_shape(hid_t space, const std::string& what) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail(what);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) check_status(H5Sget_simple_extent_dims(space, dims.data(), nullptr), what);
  return Shape(dims.begin(), dims.end());
}

std::size_t element_count(const Shape& shape) {
  std::size_t n = 1;
  for (std::size_t d : shape) n *= d;
  return n;
}

// Releases the library-allocated buffers of variable-length strings after a read.
struct VlenStrings {
  std::vector<char*> ptrs;
  hid_t type, space;
  ~VlenStrings() {
    if (!ptrs.empty()) H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptrs.data());
  }
};

std::vector<std::string> to_strings(const std::vector<char*>& ptrs) {
  std::vector<std::string> out;
  out.reserve(ptrs.size());
  for (const char* p : ptrs) out.emplace_back(p ? p : "");
  return out;
}

}  // namespace

// ---- Handle ----------------------------------------------------------------------------------

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, -1)), closer_(std::exchange(other.closer_, nullptr)) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = std::exchange(other.id_, -1);
    closer_ = std::exchange(other.closer_, nullptr);
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0 && closer_) closer_(id_);
}

// ---- Object (attributes) ---------------------------------------------------------------------

bool Object::has_attribute(const std::string& attr) const {
  const htri_t exists = H5Aexists(id(), attr.c_str());
  if (exists < 0) fail(name_ + ": cannot query attribute '" + attr + "'");
  return exists > 0;
}

namespace {

// Replaces any existing attribute of that name, then writes one value (or an array).
void write_attribute(hid_t owner, const std::string& owner_name, const std::string& attr, hid_t file_t,
                     hid_t mem_t, const Handle& space, const void* buf) {
  const std::string what = owner_name + ": attribute '" + attr + "'";
  if (H5Aexists(owner, attr.c_str()) > 0) check_status(H5Adelete(owner, attr.c_str()), what);
  Handle a(check(H5Acreate2(owner, attr.c_str(), file_t, space.id(), H5P_DEFAULT, H5P_DEFAULT), what),
           H5Aclose);
  check_status(H5Awrite(a.id(), mem_t, buf), what);
}

Handle open_attribute(hid_t owner, const std::string& owner_name, const std::string& attr) {
  return Handle(
      check(H5Aopen(owner, attr.c_str(), H5P_DEFAULT), owner_name + ": cannot open attribute '" + attr + "'"),
      H5Aclose);
}

template <class T>
std::vector<T> read_numeric_attribute(hid_t owner, const std::string& owner_name, const std::string& attr) {
  Handle a = open_attribute(owner, owner_name, attr);
  const std::string what = owner_name + ": attribute '" + attr + "'";
  Handle space(check(H5Aget_space(a.id()), what), H5Sclose);
  Handle type(check(H5Aget_type(a.id()), what), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) throw Error(what + " is not numeric");
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  if (n < 0) fail(what);
  std::vector<T> out(static_cast<std::size_t>(n));
  if (n > 0) check_status(H5Aread(a.id(), memory_type<T>(), out.data()), what);
  return out;
}

}  // namespace

void Object::set_attribute(const std::string& attr, const std::string& value) {
  silence_error_stack();
  Handle type = string_type();
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  const char* p = value.c_str();
  write_attribute(id(), name_, attr, type.id(), type.id(), space, &p);
}

void Object::set_attribute(const std::string& attr, double value) {
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  write_attribute(id(), name_, attr, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space, &value);
}

void Object::set_attribute(const std::string& attr, int value) {
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  const std::int32_t v = value;
  write_attribute(id(), name_, attr, H5T_STD_I32LE, H5T_NATIVE_INT32, space, &v);
}

void Object::set_attribute(const std::string& attr, std::uint64_t value) {
  Handle space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  write_attribute(id(), name_, attr, H5T_STD_U64LE, H5T_NATIVE_UINT64, space, &value);
}

void Object::set_attribute(const std::string& attr, const std::vector<double>& values) {
  Handle space = dataspace({}, values.size(), name_ + ": attribute '" + attr + "'");
  write_attribute(id(), name_, attr, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space, values.data());
}

std::string Object::string_attribute(const std::string& attr) const {
  Handle a = open_attribute(id(), name_, attr);
  const std::string what = name_ + ": attribute '" + attr + "'";
  Handle stored(check(H5Aget_type(a.id()), what), H5Tclose);
  if (H5Tget_class(stored.id()) != H5T_STRING) throw Error(what + " is not a string");
  Handle space(check(H5Aget_space(a.id()), what), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.id()) != 1) throw Error(what + " is not a single string");
  if (H5Tis_variable_str(stored.id()) > 0) {
    Handle type = string_type();
    VlenStrings buf{std::vector<char*>(1, nullptr), type.id(), space.id()};
    check_status(H5Aread(a.id(), type.id(), buf.ptrs.data()), what);
    return to_strings(buf.ptrs).front();
  }
  // Fixed-length strings (as written by other tools): read the raw bytes, drop the padding.
  const std::size_t size = H5Tget_size(stored.id());
  std::string out(size, '\0');
  check_status(H5Aread(a.id(), stored.id(), out.data()), what);
  out.resize(std::strlen(out.c_str()));
  return out;
}

double Object::double_attribute(const std::string& attr) const {
  std::vector<double> v = read_numeric_attribute<double>(id(), name_, attr);
  if (v.size() != 1) throw Error(name_ + ": attribute '" + attr + "' is not a scalar");
  return v.front();
}

int Object::int_attribute(const std::string& attr) const {
  std::vector<std::int32_t> v = read_numeric_attribute<std::int32_t>(id(), name_, attr);
  if (v.size() != 1) throw Error(name_ + ": attribute '" + attr + "' is not a scalar");
  return v.front();
}

std::uint64_t Object::uint64_attribute(const std::string& attr) const {
  std::vector<std::uint64_t> v = read_numeric_attribute<std::uint64_t>(id(), name_, attr);
  if (v.size() != 1) throw Error(name_ + ": attribute '" + attr + "' is not a scalar");
  return v.front();
}

std::vector<double> Object::double_array_attribute(const std::string& attr) const {
  return read_numeric_attribute<double>(id(), name_, attr);
}

// ---- Dataset ---------------------------------------------------------------------------------

Shape Dataset::shape() const {
  Handle space(check(H5Dget_space(id()), name_ + ": H5Dget_space"), H5Sclose);
  return space_shape(space.id(), name_);
}

// ---- Group -----------------------------------------------------------------------------------

Group Group::create_group(const std::string& child) {
  const std::string path = join(name_, child);
  return Group(Handle(check(H5Gcreate2(id(), child.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                            "cannot create group " + path),
                      H5Gclose),
               path);
}

Group Group::open_group(const std::string& child) const {
  const std::string path = join(name_, child);
  return Group(
      Handle(check(H5Gopen2(id(), child.c_str(), H5P_DEFAULT), "cannot open group " + path), H5Gclose), path);
}

bool Group::has(const std::string& child) const {
  const htri_t exists = H5Lexists(id(), child.c_str(), H5P_DEFAULT);
  if (exists < 0) fail(name_ + ": cannot look up '" + child + "'");
  return exists > 0;
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> Group::children() const {
  std::vector<std::string> names;
  check_status(H5Literate(id(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect_name, &names),
               name_ + ": cannot list members");
  return names;
}

Dataset Group::open_dataset(const std::string& child) const {
  const std::string path = join(name_, child);
  return Dataset(
      Handle(check(H5Dopen2(id(), child.c_str(), H5P_DEFAULT), "cannot open dataset " + path), H5Dclose),
      path);
}

namespace {
Handle create_dataset(hid_t parent, const std::string& child, hid_t file_t, const Handle& space,
                      const std::string& path) {
  return Handle(
      check(H5Dcreate2(parent, child.c_str(), file_t, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            "cannot create dataset " + path),
      H5Dclose);
}
}  // namespace

template <class T>
Dataset Group::write_numeric(const std::string& child, const std::vector<T>& data, const Shape& shape) {
  const std::string path = join(name_, child);
  Handle space = dataspace(shape, data.size(), path);
  Handle d = create_dataset(id(), child, file_type<T>(), space, path);
  if (!data.empty())
    check_status(H5Dwrite(d.id(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
                 "cannot write " + path);
  return Dataset(std::move(d), path);
}

Dataset Group::write(const std::string& child, const std::vector<double>& data, const Shape& shape) {
  return write_numeric(child, data, shape);
}
Dataset Group::write(const std::string& child, const std::vector<std::int32_t>& data, const Shape& shape) {
  return write_numeric(child, data, shape);
}
Dataset Group::write(const std::string& child, const std::vector<std::int8_t>& data, const Shape& shape) {
  return write_numeric(child, data, shape);
}
Dataset Group::write(const std::string& child, const std::vector<std::uint64_t>& data, const Shape& shape) {
  return write_numeric(child, data, shape);
}

Dataset Group::write(const std::string& child, const std::vector<std::string>& data, const Shape& shape) {
  const std::string path = join(name_, child);
  Handle space = dataspace(shape, data.size(), path);
  Handle type = string_type();
  Handle d = create_dataset(id(), child, type.id(), space, path);
  std::vector<const char*> ptrs;
  ptrs.reserve(data.size());
  for (const std::string& s : data) ptrs.push_back(s.c_str());
  if (!data.empty())
    check_status(H5Dwrite(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()),
                 "cannot write " + path);
  return Dataset(std::move(d), path);
}

namespace {
template <class T>
Array<T> read_numeric(const Group& g, const std::string& child) {
  Dataset d = g.open_dataset(child);
  Handle type(check(H5Dget_type(d.id()), d.name()), H5Tclose);
  const H5T_class_t cls = H5Tget_class(type.id());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) throw Error(d.name() + " is not a numeric dataset");
  Array<T> out;
  out.shape = d.shape();
  out.data.resize(element_count(out.shape));
  if (!out.data.empty())
    check_status(H5Dread(d.id(), memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data.data()),
                 "cannot read " + d.name());
  return out;
}
}  // namespace

Array<double> Group::read_double(const std::string& child) const {
  return read_numeric<double>(*this, child);
}
Array<std::int32_t> Group::read_int(const std::string& child) const {
  return read_numeric<std::int32_t>(*this, child);
}
Array<std::int8_t> Group::read_int8(const std::string& child) const {
  return read_numeric<std::int8_t>(*this, child);
}
Array<std::uint64_t> Group::read_uint64(const std::string& child) const {
  return read_numeric<std::uint64_t>(*this, child);
}

Array<std::string> Group::read_string(const std::string& child) const {
  Dataset d = open_dataset(child);
  Handle stored(check(H5Dget_type(d.id()), d.name()), H5Tclose);
  if (H5Tget_class(stored.id()) != H5T_STRING) throw Error(d.name() + " is not a string dataset");
  Array<std::string> out;
  out.shape = d.shape();
  const std::size_t n = element_count(out.shape);
  if (n == 0) return out;
  Handle space(check(H5Dget_space(d.id()), d.name()), H5Sclose);
  if (H5Tis_variable_str(stored.id()) > 0) {
    Handle type = string_type();
    VlenStrings buf{std::vector<char*>(n, nullptr), type.id(), space.id()};
    check_status(H5Dread(d.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.ptrs.data()),
                 "cannot read " + d.name());
    out.data = to_strings(buf.ptrs);
    return out;
  }
  const std::size_t size = H5Tget_size(stored.id());
  std::vector<char> raw(n * size);
  check_status(H5Dread(d.id(), stored.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()),
               "cannot read " + d.name());
  out.data.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const char* p = raw.data() + i * size;
    out.data.emplace_back(p, strnlen(p, size));
  }
  return out;
}

// ---- File ------------------------------------------------------------------------------------

File::File(Handle handle, std::string path) : Group(std::move(handle), "/"), path_(std::move(path)) {}

File File::create(const std::string& path, std::size_t user_block_bytes) {
  silence_error_stack();
  Handle fcpl(check(H5Pcreate(H5P_FILE_CREATE), "cannot create HDF5 file " + path), H5Pclose);
  if (user_block_bytes > 0)
    check_status(H5Pset_userblock(fcpl.id(), user_block_bytes), "invalid HDF5 user block size for " + path);
  return File(Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.id(), H5P_DEFAULT),
                           "cannot create HDF5 file " + path),
                     H5Fclose),
              path);
}

File File::create_in_memory(const std::string& name, std::size_t user_block_bytes) {
  silence_error_stack();
  // Memory grows in steps of this many bytes (HDF5 reallocates the image as it grows).
  constexpr std::size_t kCoreIncrement = 1 << 16;
  Handle fcpl(check(H5Pcreate(H5P_FILE_CREATE), "cannot create HDF5 file " + name), H5Pclose);
  if (user_block_bytes > 0)
    check_status(H5Pset_userblock(fcpl.id(), user_block_bytes), "invalid HDF5 user block size for " + name);
  Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "cannot create HDF5 file " + name), H5Pclose);
  check_status(H5Pset_fapl_core(fapl.id(), kCoreIncrement, 0), "cannot create HDF5 file " + name);
  return File(Handle(check(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, fcpl.id(), fapl.id()),
                           "cannot create HDF5 file " + name),
                     H5Fclose),
              name);
}

std::string File::image() {
  flush();
  const ssize_t size = H5Fget_file_image(id(), nullptr, 0);
  if (size < 0) fail("cannot take the image of " + path_);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(id(), bytes.data(), bytes.size()) != size) fail("cannot take the image of " + path_);
  return bytes;
}

File File::open_read(const std::string& path) {
  silence_error_stack();
  return File(
      Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open HDF5 file " + path),
             H5Fclose),
      path);
}

File File::open_readwrite(const std::string& path) {
  silence_error_stack();
  return File(Handle(check(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "cannot open HDF5 file " + path),
                     H5Fclose),
              path);
}

bool File::is_hdf5(const std::string& path) {
  silence_error_stack();
  const htri_t r = H5Fis_hdf5(path.c_str());
  H5Eclear2(H5E_DEFAULT);
  return r > 0;
}

void File::flush() { check_status(H5Fflush(id(), H5F_SCOPE_LOCAL), "cannot flush " + path_); }

void File::close() {
  if (!handle_.valid()) return;
  const ssize_t open_objects = H5Fget_obj_count(id(), H5F_OBJ_ALL | H5F_OBJ_LOCAL);
  if (open_objects > 1)
    throw Error(path_ + ": cannot close, " + std::to_string(open_objects - 1) + " objects still open");
  // Close explicitly (not in ~Handle) so that a failed final write is reported.
  const hid_t file_id = handle_.release();
  check_status(H5Fclose(file_id), "cannot close " + path_);
}

}  // namespace robotour::h5
