#include "dataset/mat_file.h"

#include <cerrno>
#include <cstring>

#include <matio.h>

#include <map>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::dataset::mat {

Value Value::Matrix(size_t rows, size_t cols, std::vector<double> column_major) {
  Value v;
  v.rows = rows;
  v.cols = cols;
  v.numbers = std::move(column_major);
  return v;
}

Value Value::Text(std::string s) {
  Value v;
  v.is_text = true;
  v.text = std::move(s);
  return v;
}

namespace {

matvar_t* Create(const Value& v) {
  if (v.is_text) {
    size_t dims[2] = {v.text.empty() ? 0u : 1u, v.text.size()};
    return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims,
                         const_cast<char*>(v.text.data()), 0);
  }
  size_t dims[2] = {v.rows, v.cols};
  return Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       const_cast<double*>(v.numbers.data()), 0);
}

}  // namespace

void WriteMatFile(const std::filesystem::path& path, const std::string& name,
                  const StructArray& array,
                  const std::vector<std::pair<std::string, double>>& scalars) {
  StagingFile staging(path);
  // A fixed header: MATLAB's default carries the creation date, which would change the bytes.
  mat_t* file = Mat_CreateVer(staging.path().c_str(), "MATLAB 5.0 MAT-file, written by mjnav",
                              MAT_FT_MAT5);
  MJNAV_CHECK(file != nullptr, path.string() << ": cannot create the MAT file");
  std::vector<const char*> fields;
  for (const auto& f : array.fields) fields.push_back(f.c_str());
  size_t dims[2] = {1, array.elements.size()};
  matvar_t* s = Mat_VarCreateStruct(name.c_str(), 2, dims, fields.data(), unsigned(fields.size()));
  for (size_t i = 0; i < array.elements.size(); ++i)
    for (size_t f = 0; f < fields.size(); ++f)
      Mat_VarSetStructFieldByIndex(s, f, i, Create(array.elements[i][f]));
  bool ok = Mat_VarWrite(file, s, MAT_COMPRESSION_NONE) == 0;
  Mat_VarFree(s);
  for (const auto& [scalar, value] : scalars) {
    size_t one[2] = {1, 1};
    double x = value;
    matvar_t* v = Mat_VarCreate(scalar.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &x, 0);
    ok = ok && Mat_VarWrite(file, v, MAT_COMPRESSION_NONE) == 0;
    Mat_VarFree(v);
  }
  int error = errno;
  // Mat_Close flushes the last buffered bytes: a full disk can show only here.
  if (Mat_Close(file) != 0 && ok) {
    ok = false;
    error = errno;
  }
  if (!ok) throw WriteError(path.string() + ": write failed: " + std::strerror(error));
  staging.Commit();
}

struct MatReader::Impl {
  std::string where;
  mat_t* file = nullptr;
  std::map<std::string, matvar_t*> vars;

  matvar_t* Var(const std::string& name) {
    auto it = vars.find(name);
    if (it != vars.end()) return it->second;
    matvar_t* v = Mat_VarRead(file, name.c_str());
    vars[name] = v;
    return v;
  }
  matvar_t* Field(const std::string& name, const std::string& field, size_t index) {
    matvar_t* v = Var(name);
    matvar_t* f = v ? Mat_VarGetStructFieldByName(v, field.c_str(), index) : nullptr;
    MJNAV_CHECK(f != nullptr, where << ": " << name << "(" << index + 1 << ") has no field '"
                                    << field << "'");
    return f;
  }
};

MatReader::MatReader(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  impl_->where = path.string();
  MJNAV_CHECK(std::filesystem::is_regular_file(path), path.string() << ": no such file");
  impl_->file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  MJNAV_CHECK(impl_->file != nullptr, path.string() << ": not a MATLAB file (or damaged)");
}

MatReader::~MatReader() {
  for (auto& [name, v] : impl_->vars)
    if (v) Mat_VarFree(v);
  if (impl_->file) Mat_Close(impl_->file);
}

size_t MatReader::StructSize(const std::string& name) {
  matvar_t* v = impl_->Var(name);
  MJNAV_CHECK(v != nullptr, impl_->where << ": no variable '" << name << "'");
  MJNAV_CHECK(v->class_type == MAT_C_STRUCT, impl_->where << ": '" << name << "' is not a struct array");
  size_t n = 1;
  for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
  return n;
}

bool MatReader::HasField(const std::string& name, const std::string& field) {
  matvar_t* v = impl_->Var(name);
  if (!v || v->class_type != MAT_C_STRUCT) return false;
  unsigned n = Mat_VarGetNumberOfFields(v);
  char* const* names = Mat_VarGetStructFieldnames(v);
  for (unsigned i = 0; i < n; ++i)
    if (field == names[i]) return true;
  return false;
}

std::vector<double> MatReader::Numbers(const std::string& name, const std::string& field,
                                       size_t index) {
  MJNAV_CHECK(HasField(name, field), impl_->where << ": " << name << " has no field '" << field << "'");
  matvar_t* f = impl_->Field(name, field, index);
  // A complex matrix keeps its parts in a mat_complex_split_t: reading it as doubles overflows.
  MJNAV_CHECK(f->isComplex == 0 && ((f->class_type == MAT_C_DOUBLE && f->data != nullptr &&
                                     f->data_size == sizeof(double)) ||
                                    f->nbytes == 0),
              impl_->where << ": " << name << "(" << index + 1 << ")." << field << " is not a real matrix");
  size_t n = f->data_size ? f->nbytes / f->data_size : 0;
  const double* p = static_cast<const double*>(f->data);
  return std::vector<double>(p, p + n);
}

std::string MatReader::Text(const std::string& name, const std::string& field, size_t index) {
  MJNAV_CHECK(HasField(name, field), impl_->where << ": " << name << " has no field '" << field << "'");
  matvar_t* f = impl_->Field(name, field, index);
  MJNAV_CHECK(f->class_type == MAT_C_CHAR && f->isComplex == 0,
              impl_->where << ": " << name << "(" << index + 1 << ")." << field << " is not text");
  std::string s;
  if (!f->data) return s;
  size_t n = f->data_size ? f->nbytes / f->data_size : 0;
  for (size_t i = 0; i < n; ++i) {
    if (f->data_size == 1) s += static_cast<const char*>(f->data)[i];
    else if (f->data_size == 2) s += char(static_cast<const uint16_t*>(f->data)[i]);
    else s += char(static_cast<const uint32_t*>(f->data)[i]);
  }
  return s;
}

double MatReader::Scalar(const std::string& name, double fallback) {
  matvar_t* v = impl_->Var(name);
  if (!v) return fallback;
  MJNAV_CHECK(v->class_type == MAT_C_DOUBLE && v->isComplex == 0 && v->data != nullptr &&
                  v->data_size == sizeof(double) && v->nbytes == sizeof(double),
              impl_->where << ": '" << name << "' is not a real number");
  return *static_cast<const double*>(v->data);
}

}  // namespace mjnav::dataset::mat
