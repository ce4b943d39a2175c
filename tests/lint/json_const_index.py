#!/usr/bin/env python3
"""usage: json_const_index.py SOURCE_DIR [--list]

Fails when code indexes a const JSON value with operator[]: nlohmann's const operator[] on a
missing key is undefined behaviour in a release build (an assert in a debug one), so every read
of a file goes through JsonField (core/json_io.h), .at(), .find() or .value() instead.

What it looks for, in every .cpp and .h of the libraries and the CLI: each `x[` where the nearest
declaration of `x` before it (a heuristic for its scope) declares a const JSON value or reference
(`const Json& x`, `const Json x`, `const nlohmann::json& x`, `for (const Json& x : ...)`). Members
of const objects (`record.root["a"]` where record is const) are not seen: JsonField reads them."""
import os
import re
import sys

FOLDERS = ["core", "scenes", "dataset", "renderer", "benchmark", "agent", "results", "study", "cli"]
TYPE = r"(?:Json|nlohmann::json|mjnav::Json|auto|JsonField|std::string|std::vector<[^>]*>|[A-Z]\w*)"
DECL = re.compile(r"\b(const\s+)?(%s)\s*&{0,2}\s*([A-Za-z_]\w*)\s*(?=[=;,)({:\[])" % TYPE)
JSON_TYPES = {"Json", "nlohmann::json", "mjnav::Json"}


def strip(text):
    text = re.sub(r"//[^\n]*", "", text)
    text = re.sub(r'R"\((?:.|\n)*?\)"', '""', text)
    return re.sub(r'"(?:\\.|[^"\\\n])*"', '""', text)


def main():
    root = sys.argv[1]
    problems = []
    files = 0
    for folder in FOLDERS:
        for base, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if not name.endswith((".cpp", ".h")):
                    continue
                files += 1
                path = os.path.join(base, name)
                code = strip(open(path, encoding="utf-8").read())
                decls = {}  # name -> [(offset, is a const JSON)]
                for m in DECL.finditer(code):
                    decls.setdefault(m.group(3), []).append((m.start(), bool(m.group(1)) and m.group(2) in JSON_TYPES))
                for var, found in decls.items():
                    if not any(const for _, const in found):
                        continue
                    for m in re.finditer(r"(?<![\w.>])%s\s*\[" % re.escape(var), code):
                        before = [const for at, const in found if at < m.start()]
                        if before and before[-1]:
                            line = code.count("\n", 0, m.start()) + 1
                            problems.append("%s:%d: operator[] on const JSON '%s'" % (os.path.relpath(path, root), line, var))
    for p in problems:
        print(p)
    print("json_const_index: %d files, %d uses of operator[] on a const JSON value" % (files, len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
