#include "dataset/h5_util.h"

#include <cmath>
#include <type_traits>

#include "core/error.h"

namespace mjnav::dataset::h5 {

namespace {

// The reason of the last failure, recorded by HDF5's automatic error handler.
thread_local std::string last_reason;

struct ErrorWalk {
  std::string system;     // "error message = '...'" of a failed system call
  std::string innermost;  // the deepest description
};

herr_t VisitError(unsigned, const H5E_error2_t* e, void* data) {
  auto& walk = *static_cast<ErrorWalk*>(data);
  const std::string desc = e->desc ? e->desc : "";
  const std::string key = "error message = '";
  const size_t k = desc.find(key);
  if (k != std::string::npos && walk.system.empty()) {
    const size_t end = desc.find('\'', k + key.size());
    walk.system = desc.substr(k + key.size(), end == std::string::npos ? end : end - k - key.size());
  }
  if (!desc.empty()) walk.innermost = desc;
  return 0;
}

herr_t RecordError(hid_t stack, void*) {
  ErrorWalk walk;
  H5Ewalk2(stack, H5E_WALK_DOWNWARD, VisitError, &walk);
  last_reason = walk.system.empty() ? walk.innermost : walk.system;
  return 0;
}

// HDF5 prints its error stack to stderr by default; our errors say what went wrong instead,
// with the reason recorded here.
struct QuietHdf5 {
  QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, RecordError, nullptr); }
};
const QuietHdf5 kQuiet;

H5::DSetCreatPropList CreationProps() {
  H5::DSetCreatPropList props;
  H5Pset_obj_track_times(props.getId(), false);
  return props;
}

}  // namespace

template <> const H5::PredType& TypeOf<uint8_t>() { return H5::PredType::NATIVE_UINT8; }
template <> const H5::PredType& TypeOf<uint16_t>() { return H5::PredType::NATIVE_UINT16; }
template <> const H5::PredType& TypeOf<int32_t>() { return H5::PredType::NATIVE_INT32; }
template <> const H5::PredType& TypeOf<float>() { return H5::PredType::NATIVE_FLOAT; }
template <> const H5::PredType& TypeOf<double>() { return H5::PredType::NATIVE_DOUBLE; }

std::string LastErrorReason() { return last_reason.empty() ? "HDF5 gave no reason" : last_reason; }

void ForgetLastError() { last_reason.clear(); }

FileWriter::FileWriter(const std::filesystem::path& staging, std::string final_name)
    : name_(std::move(final_name)) {
  H5::FileCreatPropList create;
  H5Pset_obj_track_times(create.getId(), false);
  try {
    file_ = std::make_unique<H5::H5File>(staging.string(), H5F_ACC_TRUNC, create);
  } catch (const H5::Exception&) {
    throw WriteError(name_ + ": cannot create the HDF5 file: " + LastErrorReason());
  }
}

FileWriter::~FileWriter() {
  if (!failed_ && !closed_) {
    try {
      Close();
    } catch (...) {
    }
  }
  if (failed_) {
    for (auto& set : held_) (void)set.release();
    (void)file_.release();
  }
}

H5::DataSet& FileWriter::Hold(H5::DataSet set) {
  held_.push_back(std::make_unique<H5::DataSet>(std::move(set)));
  return *held_.back();
}

void FileWriter::Close() {
  Guard([&] {
    // Flushed first, with everything still open, so that a full disk shows here and not in
    // H5Fclose; after a good flush, closing writes nothing more.
    if (H5Fflush(file_->getId(), H5F_SCOPE_LOCAL) < 0) throw H5::FileIException("H5Fflush", "flush failed");
    for (auto& set : held_) set->close();
    file_->close();
  });
  closed_ = true;
}

void FileWriter::Failed() {
  failed_ = true;
  throw WriteError(name_ + ": cannot write: " + LastErrorReason());
}

H5::H5File OpenFile(const std::filesystem::path& path) {
  MJNAV_CHECK(std::filesystem::is_regular_file(path), path.string() << ": no such file");
  htri_t is_hdf5 = H5Fis_hdf5(path.string().c_str());
  MJNAV_CHECK(is_hdf5 > 0, path.string() << ": not an HDF5 file (truncated or another format)");
  try {
    return H5::H5File(path.string(), H5F_ACC_RDONLY);
  } catch (const H5::Exception&) {
    MJNAV_FAIL(path.string() << ": cannot open as HDF5 (truncated or damaged)");
  }
}

void CreateGroup(H5::H5File& file, const std::string& name) {
  hid_t props = H5Pcreate(H5P_GROUP_CREATE);
  H5Pset_obj_track_times(props, false);
  hid_t group = H5Gcreate2(file.getId(), name.c_str(), H5P_DEFAULT, props, H5P_DEFAULT);
  H5Pclose(props);
  if (group < 0) throw H5::GroupIException("CreateGroup", "cannot create group '" + name + "'");
  H5Gclose(group);
}

template <typename T>
H5::DataSet CreateRowArray(H5::H5File& file, const std::string& name,
                           const std::vector<hsize_t>& dims, int level) {
  H5::DSetCreatPropList props = CreationProps();
  std::vector<hsize_t> chunk = dims;
  chunk[0] = 1;
  bool empty = false;
  for (hsize_t d : dims) empty = empty || d == 0;
  if (!empty) {
    props.setChunk(int(chunk.size()), chunk.data());
    if (level > 0) {
      props.setShuffle();
      props.setDeflate(level);
    }
  }
  H5::DataSpace space(int(dims.size()), dims.data());
  return file.createDataSet(name, TypeOf<T>(), space, props);
}

template <typename T>
void WriteRows(H5::DataSet& set, hsize_t begin, hsize_t count, const T* data) {
  if (count == 0) return;
  H5::DataSpace space = set.getSpace();
  std::vector<hsize_t> dims(space.getSimpleExtentNdims());
  space.getSimpleExtentDims(dims.data());
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = begin;
  extent[0] = count;
  space.selectHyperslab(H5S_SELECT_SET, extent.data(), start.data());
  H5::DataSpace memory(int(extent.size()), extent.data());
  set.write(data, TypeOf<T>(), memory, space);
}

template <typename T>
void WriteArray(H5::H5File& file, const std::string& name, const std::vector<hsize_t>& dims,
                const T* data, int level) {
  H5::DataSet set;
  if (level > 0) {
    set = CreateRowArray<T>(file, name, dims, level);
  } else {
    H5::DataSpace space(int(dims.size()), dims.data());
    set = file.createDataSet(name, TypeOf<T>(), space, CreationProps());
  }
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total > 0) set.write(data, TypeOf<T>());
}

void WriteStrings(H5::H5File& file, const std::string& name, const std::vector<std::string>& s) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  hsize_t n = s.size();
  H5::DataSpace space(1, &n);
  H5::DataSet set = file.createDataSet(name, type, space, CreationProps());
  std::vector<const char*> pointers;
  for (const auto& x : s) pointers.push_back(x.c_str());
  if (n > 0) set.write(pointers.data(), type);
}

void SetAttribute(H5::H5Object& where, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute a = where.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  const char* p = value.c_str();
  a.write(type, &p);
}

void SetAttribute(H5::H5Object& where, const std::string& name, double value) {
  H5::Attribute a = where.createAttribute(name, H5::PredType::NATIVE_DOUBLE,
                                          H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_DOUBLE, &value);
}

void SetAttribute(H5::H5Object& where, const std::string& name, int64_t value) {
  H5::Attribute a = where.createAttribute(name, H5::PredType::NATIVE_INT64,
                                          H5::DataSpace(H5S_SCALAR));
  a.write(H5::PredType::NATIVE_INT64, &value);
}

void SetAttribute(H5::H5Object& where, const std::string& name, const std::vector<double>& v) {
  hsize_t n = v.size();
  H5::Attribute a = where.createAttribute(name, H5::PredType::NATIVE_DOUBLE,
                                          H5::DataSpace(1, &n));
  a.write(H5::PredType::NATIVE_DOUBLE, v.data());
}

template <typename T>
void Reader::CheckStoredType(const H5::DataSet& set, const std::string& name) const {
  H5T_class_t stored = H5T_NO_CLASS;
  try {
    stored = set.getTypeClass();
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": dataset '" << name << "' has an unreadable type (damaged file)");
  }
  // HDF5 converts floats to integers by truncation: 2.7 in graph/next would silently become 2.
  if (std::is_integral_v<T>) {
    MJNAV_CHECK(stored == H5T_INTEGER,
                where_ << ": dataset '" << name << "' must hold integers");
  } else {
    MJNAV_CHECK(stored == H5T_INTEGER || stored == H5T_FLOAT,
                where_ << ": dataset '" << name << "' must hold numbers");
  }
}

hsize_t Reader::CheckedCount(const std::vector<hsize_t>& dims, size_t element_bytes,
                             const std::string& name) const {
  hsize_t total = 1;
  for (hsize_t d : dims) {
    MJNAV_CHECK(d == 0 || total <= kMaxArrayBytes / element_bytes / d,
                where_ << ": dataset '" << name << "' claims more than "
                       << (kMaxArrayBytes >> 30) << " GiB");
    total *= d;
  }
  return total;
}

Reader::Reader(const std::filesystem::path& path) : where_(path.string()), file_(OpenFile(path)) {}

bool Reader::Has(const std::string& name) const {
  try {
    // nameExists does not look through missing intermediate groups: check each level.
    std::string prefix;
    size_t pos = 0;
    while (true) {
      size_t slash = name.find('/', pos);
      prefix = name.substr(0, slash);
      if (!file_.nameExists(prefix)) return false;
      if (slash == std::string::npos) return true;
      pos = slash + 1;
    }
  } catch (const H5::Exception&) {
    return false;
  }
}

H5::DataSet Reader::Open(const std::string& name) const {
  MJNAV_CHECK(Has(name), where_ << ": missing dataset '" << name
                                << "' (not an mjnav file of this kind, or written by another tool)");
  try {
    return file_.openDataSet(name);
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": dataset '" << name << "' cannot be read (damaged file)");
  }
}

std::vector<hsize_t> Reader::Shape(const std::string& name) const {
  H5::DataSpace space = Open(name).getSpace();
  std::vector<hsize_t> dims(space.getSimpleExtentNdims());
  space.getSimpleExtentDims(dims.data());
  return dims;
}

template <typename T>
std::vector<T> Reader::Array(const std::string& name, const std::vector<hsize_t>& expected) const {
  H5::DataSet set = Open(name);
  std::vector<hsize_t> dims = Shape(name);
  auto describe = [](const std::vector<hsize_t>& d) {
    std::string s;
    for (size_t i = 0; i < d.size(); ++i) s += (i ? " x " : "") + (d[i] ? std::to_string(d[i]) : std::string("N"));
    return s.empty() ? std::string("scalar") : s;
  };
  bool ok = dims.size() == expected.size();
  for (size_t i = 0; ok && i < dims.size(); ++i) ok = expected[i] == 0 || expected[i] == dims[i];
  MJNAV_CHECK(ok, where_ << ": dataset '" << name << "' has shape " << describe(dims)
                         << ", expected " << describe(expected));
  CheckStoredType<T>(set, name);
  hsize_t total = CheckedCount(dims, sizeof(T), name);
  std::vector<T> out(total);
  try {
    if (total > 0) set.read(out.data(), TypeOf<T>());
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": dataset '" << name << "' cannot be read as "
                      << "numbers (damaged file or another type)");
  }
  return out;
}

template <typename T>
std::vector<T> Reader::Rows(const std::string& name, hsize_t begin, hsize_t count) const {
  H5::DataSet set = Open(name);
  H5::DataSpace space = set.getSpace();
  std::vector<hsize_t> dims(space.getSimpleExtentNdims());
  space.getSimpleExtentDims(dims.data());
  MJNAV_CHECK(!dims.empty() && begin + count <= dims[0],
              where_ << ": dataset '" << name << "': rows " << begin << ".." << begin + count
                     << " out of range");
  CheckStoredType<T>(set, name);
  std::vector<hsize_t> start(dims.size(), 0), extent = dims;
  start[0] = begin;
  extent[0] = count;
  hsize_t total = CheckedCount(extent, sizeof(T), name);
  std::vector<T> out(total);
  if (total == 0) return out;
  space.selectHyperslab(H5S_SELECT_SET, extent.data(), start.data());
  H5::DataSpace memory(int(extent.size()), extent.data());
  try {
    set.read(out.data(), TypeOf<T>(), memory, space);
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": dataset '" << name << "': rows " << begin << ".." << begin + count
                      << " cannot be read (truncated or damaged file)");
  }
  return out;
}

std::vector<std::string> Reader::Strings(const std::string& name, hsize_t expected) const {
  H5::DataSet set = Open(name);
  std::vector<hsize_t> dims = Shape(name);
  MJNAV_CHECK(dims.size() == 1 && dims[0] == expected,
              where_ << ": dataset '" << name << "' should hold " << expected << " strings");
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  std::vector<char*> pointers(expected, nullptr);
  try {
    if (expected > 0) set.read(pointers.data(), type);
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": dataset '" << name << "' is not a list of strings");
  }
  std::vector<std::string> out;
  for (char* p : pointers) out.emplace_back(p ? p : "");
  if (expected > 0) {
    H5::DataSpace space = set.getSpace();
    H5Dvlen_reclaim(type.getId(), space.getId(), H5P_DEFAULT, pointers.data());
  }
  return out;
}

bool Reader::HasAttribute(const std::string& name) const {
  try {
    return file_.attrExists(name);
  } catch (const H5::Exception&) {
    return false;
  }
}

H5::Attribute Reader::OpenAttribute(const std::string& name) const {
  MJNAV_CHECK(HasAttribute(name), where_ << ": missing attribute '" << name
                                         << "' (not an mjnav file of this kind)");
  return file_.openAttribute(name);
}

std::string Reader::StringAttribute(const std::string& name) const {
  try {
    H5::Attribute a = OpenAttribute(name);
    // HDF5's read(type, std::string&) reads every element into one string's buffer: with a
    // variable-length string array that writes several pointers into one.
    MJNAV_CHECK(a.getTypeClass() == H5T_STRING && a.getSpace().getSimpleExtentNpoints() == 1,
                where_ << ": attribute '" << name << "' is not one string");
    std::string value;
    a.read(a.getStrType(), value);
    return value;
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": attribute '" << name << "' cannot be read (damaged file)");
  }
}

double Reader::NumberAttribute(const std::string& name) const {
  std::vector<double> v = NumbersAttribute(name);
  MJNAV_CHECK(v.size() == 1, where_ << ": attribute '" << name << "' is not one number");
  return v[0];
}

int Reader::IntAttribute(const std::string& name, int min, int max) const {
  double v = NumberAttribute(name);
  MJNAV_CHECK(v == std::floor(v) && v >= min && v <= max,
              where_ << ": attribute '" << name << "' must be an integer in [" << min << ", "
                     << max << "], got " << v);
  return int(v);
}

hsize_t Reader::Length(const std::string& name) const {
  std::vector<hsize_t> dims = Shape(name);
  MJNAV_CHECK(!dims.empty(), where_ << ": dataset '" << name << "' is a scalar, expected rows");
  return dims[0];
}

std::vector<double> Reader::NumbersAttribute(const std::string& name) const {
  try {
    H5::Attribute a = OpenAttribute(name);
    MJNAV_CHECK(a.getTypeClass() == H5T_INTEGER || a.getTypeClass() == H5T_FLOAT,
                where_ << ": attribute '" << name << "' is not a number");
    hssize_t points = a.getSpace().getSimpleExtentNpoints();
    MJNAV_CHECK(points >= 0 && points <= 1'000'000,
                where_ << ": attribute '" << name << "' has " << points << " values");
    std::vector<double> v(points);
    if (points > 0) a.read(H5::PredType::NATIVE_DOUBLE, v.data());
    for (double x : v)
      MJNAV_CHECK(std::isfinite(x), where_ << ": attribute '" << name << "' must be finite");
    return v;
  } catch (const H5::Exception&) {
    MJNAV_FAIL(where_ << ": attribute '" << name << "' cannot be read (damaged file)");
  }
}

#define MJNAV_H5_INSTANTIATE(T)                                                               \
  template void WriteArray<T>(H5::H5File&, const std::string&, const std::vector<hsize_t>&,   \
                              const T*, int);                                                 \
  template H5::DataSet CreateRowArray<T>(H5::H5File&, const std::string&,                     \
                                         const std::vector<hsize_t>&, int);                   \
  template void WriteRows<T>(H5::DataSet&, hsize_t, hsize_t, const T*);                       \
  template std::vector<T> Reader::Array<T>(const std::string&, const std::vector<hsize_t>&)   \
      const;                                                                                  \
  template std::vector<T> Reader::Rows<T>(const std::string&, hsize_t, hsize_t) const;
MJNAV_H5_INSTANTIATE(uint8_t)
MJNAV_H5_INSTANTIATE(uint16_t)
MJNAV_H5_INSTANTIATE(int32_t)
MJNAV_H5_INSTANTIATE(float)
MJNAV_H5_INSTANTIATE(double)
#undef MJNAV_H5_INSTANTIATE

}  // namespace mjnav::dataset::h5
