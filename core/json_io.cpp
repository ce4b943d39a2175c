#include "core/json_io.h"

#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav {

Json ParseJson(const std::string& text, const std::string& source) {
  // The callback sees the depth of every value before it is built, so deep input stops at once.
  auto limit_depth = [&](int depth, Json::parse_event_t, Json&) {
    MJNAV_CHECK(depth <= kMaxJsonDepth,
                source << ": nested deeper than " << kMaxJsonDepth << " levels");
    return true;
  };
  try {
    return Json::parse(text, limit_depth);
  } catch (const Json::parse_error& e) {
    MJNAV_FAIL(source << ": not valid JSON at byte " << e.byte);
  } catch (const Json::out_of_range& e) {
    // nlohmann's 406: a number that does not fit a double (1e400).
    MJNAV_FAIL(source << ": not valid JSON: a number is out of range");
  } catch (const Json::exception& e) {
    MJNAV_FAIL(source << ": not valid JSON (" << e.what() << ")");
  }
}

Json ReadJsonFile(const std::filesystem::path& path) {
  std::error_code ec;
  const uintmax_t bytes = std::filesystem::file_size(path, ec);
  MJNAV_CHECK(ec || bytes <= kMaxJsonFileBytes,
              path.string() << ": " << bytes << " bytes, more than the " << (kMaxJsonFileBytes >> 20)
                            << " MiB a JSON file of mjnav may have");
  return ParseJson(ReadFile(path), path.string());
}

void WriteJsonFile(const std::filesystem::path& path, const Json& j) {
  WriteFileAtomic(path, j.dump(1) + "\n");
}

JsonField::JsonField(const Json& value, std::string file, std::string path)
    : value_(value), file_(std::move(file)), path_(std::move(path)) {}

void JsonField::Fail(const std::string& problem) const {
  MJNAV_FAIL(file_ << ": " << (path_.empty() ? "(top level)" : path_) << ": " << problem);
}

JsonField JsonField::operator[](const std::string& key) const {
  std::string child = path_.empty() ? key : path_ + "." + key;
  if (!value_.is_object()) Fail("must be an object");
  auto it = value_.find(key);
  if (it == value_.end()) JsonField(value_, file_, child).Fail("missing");
  return JsonField(*it, file_, child);
}

JsonField JsonField::operator[](size_t index) const {
  if (!value_.is_array()) Fail("must be an array");
  std::string child = path_ + "[" + std::to_string(index) + "]";
  if (index >= value_.size()) JsonField(value_, file_, child).Fail("missing");
  return JsonField(value_[index], file_, child);
}

bool JsonField::Has(const std::string& key) const {
  return value_.is_object() && value_.contains(key);
}

size_t JsonField::Size() const {
  if (!value_.is_array()) Fail("must be an array");
  return value_.size();
}

double JsonField::Number() const {
  if (!value_.is_number()) Fail("must be a number");
  double v = value_.get<double>();
  if (!std::isfinite(v)) Fail("must be finite");
  return v;
}

double JsonField::PositiveNumber() const {
  double v = Number();
  if (!(v > 0)) Fail("must be positive, got " + value_.dump());
  return v;
}

double JsonField::NonNegativeNumber() const {
  double v = Number();
  if (v < 0) Fail("must not be negative, got " + value_.dump());
  return v;
}

double JsonField::NumberIn(double min, double max) const {
  double v = Number();
  if (v < min || v > max) {
    std::ostringstream range;
    range << "must be in [" << min << ", " << max << "], got " << value_.dump();
    Fail(range.str());
  }
  return v;
}

int JsonField::Int(int64_t min, int64_t max) const {
  if (!value_.is_number_integer()) Fail("must be an integer");
  // Compared in 64 bits before narrowing, so 2^32 + 3 is refused instead of read as 3.
  bool in_range = false;
  if (value_.is_number_unsigned()) {
    uint64_t v = value_.get<uint64_t>();
    in_range = v <= static_cast<uint64_t>(INT64_MAX) && static_cast<int64_t>(v) >= min &&
               static_cast<int64_t>(v) <= max;
  } else {
    int64_t v = value_.get<int64_t>();
    in_range = v >= min && v <= max;
  }
  if (!in_range) {
    Fail("must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         value_.dump());
  }
  return static_cast<int>(value_.get<int64_t>());
}

uint64_t JsonField::UInt64() const {
  if (!value_.is_number_integer()) Fail("must be an integer");
  if (!value_.is_number_unsigned()) Fail("must not be negative, got " + value_.dump());
  return value_.get<uint64_t>();
}

std::string JsonField::String() const {
  if (!value_.is_string()) Fail("must be a string");
  return value_.get<std::string>();
}

bool JsonField::Bool() const {
  if (!value_.is_boolean()) Fail("must be true or false");
  return value_.get<bool>();
}

void JsonField::AllowOnly(std::initializer_list<const char*> allowed) const {
  if (!value_.is_object()) Fail("must be an object");
  for (const auto& item : value_.items()) {
    bool known = false;
    for (const char* name : allowed) known = known || item.key() == name;
    if (!known) {
      std::string child = path_.empty() ? item.key() : path_ + "." + item.key();
      JsonField(item.value(), file_, child).Fail("unknown field");
    }
  }
}

std::string FirstMemberDifference(const Json& here, const Json& there) {
  if (!here.is_object()) return here == there ? "" : "(value): " + here.dump() + " here, " + there.dump() + " there";
  for (auto it = here.begin(); it != here.end(); ++it) {
    const Json other = there.is_object() && there.contains(it.key()) ? there.at(it.key()) : Json();
    if (it.value() != other) return it.key() + ": " + it.value().dump() + " here, " + other.dump() + " there";
  }
  return "";
}

}  // namespace mjnav
