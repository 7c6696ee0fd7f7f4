# SPDX-License-Identifier: GPL-3.0-or-later
# The CI scripts: .ci/check-deps finds the Debian packages the configure step used that
# .ci/install-deps does not install. Needs dpkg and apt-cache (Debian).
find_program(FURROW_BASH bash)
if(FURROW_BASH)
    add_test(NAME check_deps_test
             COMMAND ${FURROW_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/check_deps_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(check_deps_test PROPERTIES TIMEOUT 300)
endif()
