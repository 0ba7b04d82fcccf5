#!/usr/bin/env bash
# Static analysis of src/ with cppcheck, and the formatting of every C++
# source with clang-format (Google style, .clang-format); this script is the
# configuration.  Fails on any finding.  Suppress a cppcheck finding in
# place with "// cppcheck-suppress <id>" and a reason, never here wholesale.
set -euo pipefail
cd "$(dirname "$0")/.."
cppcheck --enable=warning,performance,portability --std=c++17 --inline-suppr \
  --quiet --error-exitcode=1 -I include -I src --suppress=missingIncludeSystem src
echo "cppcheck: src/ clean"
find src include tests tools \( -name '*.cc' -o -name '*.h' \) -print0 |
  xargs -0 clang-format --dry-run --Werror
echo "clang-format: every source formatted"
