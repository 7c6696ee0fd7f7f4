#!/usr/bin/env bash
# .ci/check-deps against this build: it passes with .ci/install-deps as it is, and it fails,
# naming the package, when install-deps loses a package the configure step used: a package
# config (libqt6opengl6-dev: Qt6OpenGLConfig.cmake, which qt6-charts-dev needs but does not
# pull in) and a library found by find_library and pkg-config (libxkbcommon-dev).
#   check_deps_test.sh SOURCE_DIR BUILD_DIR
set -uo pipefail
source_dir=$1
build_dir=$2
check="$source_dir/.ci/check-deps"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=0

if ! output=$(bash "$check" "$build_dir" 2>&1); then
    echo "FAIL: check-deps fails with the real .ci/install-deps:"
    echo "$output"
    failed=1
fi

for package in libqt6opengl6-dev libxkbcommon-dev; do
    list="$scratch/install-deps-without-$package"
    sed "s/[[:space:]]$package\\b//" "$source_dir/.ci/install-deps" >"$list"
    if bash "$list" --list | grep -qx "$package"; then
        echo "FAIL: could not take $package out of a copy of install-deps"
        failed=1
        continue
    fi
    output=$(bash "$check" "$build_dir" "$list" 2>&1)
    status=$?
    if [ $status -ne 1 ]; then
        echo "FAIL: without $package check-deps exits with $status, not 1:"
        echo "$output"
        failed=1
    elif ! grep -q "^check-deps: $package is not in .ci/install-deps" <<<"$output"; then
        echo "FAIL: without $package check-deps does not name it:"
        echo "$output"
        failed=1
    fi
done

[ $failed -eq 0 ] && echo "PASS"
exit $failed
