#pragma once
// Small RAII wrappers over the HDF5 C API: files, groups and datasets (double, int32, int8,
// uint64 and UTF-8 string elements in 1-D/2-D/3-D shapes) with attributes (string, double, int,
// uint64, double array). The HDF5 error printer is silenced: every failure becomes an h5::Error whose
// message names the object and carries the innermost HDF5 error description. The HDF5 headers
// stay private to robotour_io: identifiers appear here as their underlying integer type.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace robotour::h5 {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Dimensions of a dataset, outermost first (row-major, as h5py shows them). Empty = 1-D of the
// data's length when writing.
using Shape = std::vector<std::size_t>;

template <class T>
struct Array {
  std::vector<T> data;  // row-major
  Shape shape;
};

// Turns HDF5's automatic error printing off for the calling thread (done by every File and
// Object constructor; call it in a thread that uses objects created elsewhere).
void silence_error_stack();

using hid_t = std::int64_t;  // HDF5 1.10 identifier (checked against <hdf5.h> in the .cpp)

// Owns one hid_t and closes it with the matching H5?close function.
class Handle {
 public:
  using Closer = int (*)(hid_t);  // H5Fclose, H5Gclose, ... (herr_t is int)
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  ~Handle();
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }
  hid_t release() {
    closer_ = nullptr;
    return std::exchange(id_, -1);
  }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

// Anything that carries attributes: a file's root group, a group or a dataset.
class Object {
 public:
  hid_t id() const { return handle_.id(); }
  const std::string& name() const { return name_; }  // path inside the file, for messages

  bool has_attribute(const std::string& attr) const;
  void set_attribute(const std::string& attr, const std::string& value);
  void set_attribute(const std::string& attr, const char* value) { set_attribute(attr, std::string(value)); }
  void set_attribute(const std::string& attr, double value);
  void set_attribute(const std::string& attr, int value);
  void set_attribute(const std::string& attr, std::uint64_t value);  // seeds, counts, hashes
  void set_attribute(const std::string& attr, const std::vector<double>& values);
  std::string string_attribute(const std::string& attr) const;
  double double_attribute(const std::string& attr) const;
  int int_attribute(const std::string& attr) const;
  std::uint64_t uint64_attribute(const std::string& attr) const;
  std::vector<double> double_array_attribute(const std::string& attr) const;

 protected:
  Object(Handle handle, std::string name) : handle_(std::move(handle)), name_(std::move(name)) {
    silence_error_stack();
  }
  Handle handle_;
  std::string name_;
};

class Dataset : public Object {
 public:
  Shape shape() const;

 private:
  friend class Group;
  using Object::Object;
};

class Group : public Object {
 public:
  Group create_group(const std::string& child);
  Group open_group(const std::string& child) const;
  bool has(const std::string& child) const;  // group or dataset of that name
  std::vector<std::string> children() const;

  // Writes a new dataset; shape's element product must equal data.size() (empty shape = 1-D).
  Dataset write(const std::string& child, const std::vector<double>& data, const Shape& shape = {});
  Dataset write(const std::string& child, const std::vector<std::int32_t>& data, const Shape& shape = {});
  Dataset write(const std::string& child, const std::vector<std::int8_t>& data, const Shape& shape = {});
  Dataset write(const std::string& child, const std::vector<std::uint64_t>& data, const Shape& shape = {});
  Dataset write(const std::string& child, const std::vector<std::string>& data, const Shape& shape = {});

  Dataset open_dataset(const std::string& child) const;
  // Reads convert from the stored numeric type (HDF5 conversion); strings must be stored as strings.
  Array<double> read_double(const std::string& child) const;
  Array<std::int32_t> read_int(const std::string& child) const;
  Array<std::int8_t> read_int8(const std::string& child) const;
  Array<std::uint64_t> read_uint64(const std::string& child) const;
  Array<std::string> read_string(const std::string& child) const;

 protected:
  friend class File;
  using Object::Object;

 private:
  template <class T>
  Dataset write_numeric(const std::string& child, const std::vector<T>& data, const Shape& shape);
};

class File : public Group {
 public:
  // Truncates an existing file. user_block_bytes > 0 reserves that many bytes at the start that
  // HDF5 never interprets (a power of two ≥ 512; io/file_seal.hpp keeps a checksum there).
  static File create(const std::string& path, std::size_t user_block_bytes = 0);
  // A file built in memory (HDF5's core driver, no backing store): nothing touches the disk.
  // Write it with image() and write_file_bytes() (io/file_bytes.hpp). Files robotour writes are made this way because
  // HDF5 1.10 crashes at process exit after an H5Fclose that failed to write (e.g. on a full disk);
  // a plain POSIX write fails cleanly instead. `name` is used in messages only.
  static File create_in_memory(const std::string& name, std::size_t user_block_bytes = 0);
  static File open_read(const std::string& path);
  static File open_readwrite(const std::string& path);
  static bool is_hdf5(const std::string& path);  // false for a missing or non-HDF5 file
  const std::string& path() const { return path_; }
  void flush();
  // The file's bytes after its user block (flushed first), for a file from create_in_memory: the
  // file on disk is user_block_bytes of user block followed by these.
  std::string image();
  // Closes the file now (every object opened from it must be gone); errors surface here, not in a
  // destructor. The File is unusable afterwards.
  void close();

 private:
  File(Handle handle, std::string path);
  std::string path_;
};

}  // namespace robotour::h5
