#pragma once
// The Java .properties format Sweet Home 3D catalogs use.

#include <map>
#include <string>

namespace mjnav::scenes {

/// Parses a .properties file: ISO-8859-1 bytes, '#'/'!' comments, '=' ':' or blank as the
/// separator, backslash line continuations and escapes (\uXXXX, \t, \n, ...). Values come
/// back as UTF-8. A later duplicate key replaces an earlier one, as in java.util.Properties.
std::map<std::string, std::string> ParseJavaProperties(const std::string& bytes);

}  // namespace mjnav::scenes
