#pragma once
// Small typed helpers over the HDF5 C++ API for the dataset formats: deterministic files (no
// object timestamps), typed arrays, strings and attributes, and read errors that name the file
// and the missing dataset or attribute. Only the dataset library's .cpp files include it.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <H5Cpp.h>

#include "core/error.h"

namespace mjnav::dataset::h5 {

/// Largest array a reader allocates from what a file claims.
constexpr hsize_t kMaxArrayBytes = hsize_t(8) << 30;

template <typename T> const H5::PredType& TypeOf();

/// Why the last HDF5 call failed, from HDF5's error stack: the system's message where a read
/// or write failed ("No space left on device"), else HDF5's innermost description.
std::string LastErrorReason();
/// Forgets the recorded reason (before a new series of calls).
void ForgetLastError();

/// An HDF5 file being written (under a staging name; `final_name` is what errors name), created
/// (truncated) with object timestamps off, so equal content gives equal bytes. An HDF5 failure
/// inside Guard or Close becomes one WriteError "FINAL: cannot write: REASON" (a full disk:
/// "No space left on device"). After a failure the file and the datasets it holds are
/// abandoned, never closed: HDF5 1.10 crashes closing a file a failed write left behind (in its
/// teardown at exit too, which mjnav's main skips after an error), and its C++ destructors print
/// to stderr. The staged file itself is removed by its StagingFile.
class FileWriter {
 public:
  FileWriter(const std::filesystem::path& staging, std::string final_name);
  /// Closes a healthy file (a failed close is ignored here: call Close to see it).
  ~FileWriter();
  FileWriter(const FileWriter&) = delete;
  FileWriter& operator=(const FileWriter&) = delete;

  H5::H5File& file() { return *file_; }
  /// Keeps `set` open between Guard calls (row arrays written piece by piece).
  H5::DataSet& Hold(H5::DataSet set);
  /// Runs `write`, which uses file() and held datasets; an HDF5 failure fails naming the file.
  template <class Write>
  void Guard(Write&& write);
  /// Closes the held datasets and the file; a failed flush fails naming the file.
  void Close();

 private:
  [[noreturn]] void Failed();
  std::string name_;
  std::unique_ptr<H5::H5File> file_;
  std::vector<std::unique_ptr<H5::DataSet>> held_;
  bool failed_ = false;
  bool closed_ = false;
};

template <class Write>
void FileWriter::Guard(Write&& write) {
  MJNAV_CHECK(!failed_ && !closed_, name_ << ": written after it failed or was closed");
  ForgetLastError();
  try {
    write();
  } catch (const H5::Exception&) {
    Failed();
  } catch (...) {
    failed_ = true;
    throw;
  }
}
/// Opens for reading; a missing, truncated or foreign file fails naming `path`.
H5::H5File OpenFile(const std::filesystem::path& path);

void CreateGroup(H5::H5File& file, const std::string& name);

/// Writes a whole array of shape `dims`, chunked and compressed (deflate `level`, 0 = none,
/// chunks of one row along the first axis) when `level` > 0.
template <typename T>
void WriteArray(H5::H5File& file, const std::string& name, const std::vector<hsize_t>& dims,
                const T* data, int level = 0);
void WriteStrings(H5::H5File& file, const std::string& name, const std::vector<std::string>& s);

/// Creates an empty chunked array to be filled in row ranges with WriteRows.
template <typename T>
H5::DataSet CreateRowArray(H5::H5File& file, const std::string& name,
                           const std::vector<hsize_t>& dims, int level);
/// Writes rows [begin, begin + count) of an array created by CreateRowArray.
template <typename T>
void WriteRows(H5::DataSet& set, hsize_t begin, hsize_t count, const T* data);

void SetAttribute(H5::H5Object& where, const std::string& name, const std::string& value);
void SetAttribute(H5::H5Object& where, const std::string& name, double value);
void SetAttribute(H5::H5Object& where, const std::string& name, int64_t value);
void SetAttribute(H5::H5Object& where, const std::string& name, const std::vector<double>& v);

/// Readers: each names `file` and the dataset or attribute when it is missing or mistyped.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& path);
  const std::string& where() const { return where_; }
  H5::H5File& file() { return file_; }
  bool Has(const std::string& name) const;
  /// Shape of a dataset.
  std::vector<hsize_t> Shape(const std::string& name) const;
  /// A whole dataset, converted to T; checks the rank and (where not 0) each extent.
  template <typename T>
  std::vector<T> Array(const std::string& name, const std::vector<hsize_t>& expected) const;
  /// Rows [begin, begin + count) of a dataset along its first axis.
  template <typename T>
  std::vector<T> Rows(const std::string& name, hsize_t begin, hsize_t count) const;
  std::vector<std::string> Strings(const std::string& name, hsize_t expected) const;
  std::string StringAttribute(const std::string& name) const;
  double NumberAttribute(const std::string& name) const;
  /// One integer in [min, max]; a fraction, NaN or out-of-range value fails naming it.
  int IntAttribute(const std::string& name, int min, int max) const;
  /// The first extent of a dataset (its number of rows); a scalar dataset fails.
  hsize_t Length(const std::string& name) const;
  std::vector<double> NumbersAttribute(const std::string& name) const;
  bool HasAttribute(const std::string& name) const;

 private:
  H5::DataSet Open(const std::string& name) const;
  /// Fails unless the stored type converts to T without losing more than float rounding.
  template <typename T>
  void CheckStoredType(const H5::DataSet& set, const std::string& name) const;
  /// The product of `dims`, failing when the array would take more than kMaxArrayBytes.
  hsize_t CheckedCount(const std::vector<hsize_t>& dims, size_t element_bytes,
                       const std::string& name) const;
  H5::Attribute OpenAttribute(const std::string& name) const;
  std::string where_;
  H5::H5File file_;
};

}  // namespace mjnav::dataset::h5
