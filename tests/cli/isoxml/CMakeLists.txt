# SPDX-License-Identifier: GPL-3.0-or-later
# furrow-cli plan --isoxml, run as a process; the TASKDATA.XML checked by xmllint against the
# ISO 11783-10 schema in the fixtures.
find_program(FURROW_XMLLINT xmllint)
furrow_add_test(test_isoxml_command SOURCES test_isoxml_command.cpp)
furrow_test_paths(test_isoxml_command FURROW_EXAMPLES_DIR ${CMAKE_SOURCE_DIR}/resources/examples
                  FURROW_ISOXML_SCHEMA ${FURROW_FIXTURES_DIR}/isoxml/ISO11783_TaskFile_V4-3.xsd)
target_compile_definitions(test_isoxml_command PRIVATE
    FURROW_XMLLINT="$<$<BOOL:${FURROW_XMLLINT}>:${FURROW_XMLLINT}>")
add_dependencies(test_isoxml_command furrow-cli)
