#pragma once
// Reading JSON files with errors that name the file and the field, and writing them
// deterministically.

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace mjnav {

using Json = nlohmann::json;

/// Deepest nesting of arrays and objects a JSON input may have (deeper input is refused
/// before anything recursive, such as printing or comparing it, can exhaust the stack).
constexpr int kMaxJsonDepth = 64;

/// Parses JSON text from `source` (a file name for messages); a syntax error, a number out of
/// range or nesting deeper than kMaxJsonDepth fails naming `source`.
Json ParseJson(const std::string& text, const std::string& source);

/// Largest JSON file read (a bench of the paper's size writes results.json of tens of MB;
/// parsed JSON takes up to about ten times its text).
constexpr uintmax_t kMaxJsonFileBytes = uintmax_t(256) << 20;

/// Parses a JSON file; a syntax error names the file and the byte offset, a file over
/// kMaxJsonFileBytes is refused before it is read.
Json ReadJsonFile(const std::filesystem::path& path);

/// Writes `j` pretty-printed (keys sorted, so the same value gives the same bytes), atomically.
void WriteJsonFile(const std::filesystem::path& path, const Json& j);

/// "" when the objects agree on every member of `here`, else "KEY: A here, B there" for the
/// first member (in key order) that differs: config comparisons name the field.
std::string FirstMemberDifference(const Json& here, const Json& there);

/// A view of one value inside a parsed JSON document that knows where it is, so every
/// problem is reported as "FILE: objects[3].size: must be positive".
class JsonField {
 public:
  JsonField(const Json& value, std::string file, std::string path = "");

  /// A required member of an object.
  JsonField operator[](const std::string& key) const;
  /// An element of an array.
  JsonField operator[](size_t index) const;
  bool Has(const std::string& key) const;
  /// Number of elements of an array (fails if not an array).
  size_t Size() const;

  double Number() const;
  double PositiveNumber() const;
  double NonNegativeNumber() const;
  /// A finite number in [min, max]; the range is named when it fails.
  double NumberIn(double min, double max) const;
  /// An integer in [min, max] (the default: any 32-bit int); the range is named when it fails.
  int Int(int64_t min = INT32_MIN, int64_t max = INT32_MAX) const;
  /// A non-negative integer that fits 64 bits (seeds, hashes).
  uint64_t UInt64() const;
  std::string String() const;
  bool Bool() const;
  const Json& raw() const { return value_; }
  const std::string& path() const { return path_; }

  /// Fails if the object has a member not in `allowed`.
  void AllowOnly(std::initializer_list<const char*> allowed) const;
  /// Throws mjnav::Error "FILE: PATH: problem".
  [[noreturn]] void Fail(const std::string& problem) const;

 private:
  const Json& value_;
  std::string file_;
  std::string path_;
};

}  // namespace mjnav
