#!/usr/bin/env bash
# Static analysis of src/ with cppcheck; this script is the configuration.
# Fails on any finding.  Suppress a finding in place with
# "// cppcheck-suppress <id>" and a reason, never here wholesale.
set -euo pipefail
cd "$(dirname "$0")/.."
cppcheck --enable=warning,performance,portability --std=c++17 --inline-suppr \
  --quiet --error-exitcode=1 -I include -I src --suppress=missingIncludeSystem src
echo "cppcheck: src/ clean"
