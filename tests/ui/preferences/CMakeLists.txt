# SPDX-License-Identifier: GPL-3.0-or-later
furrow_add_test(preferences_test SOURCES preferences_test.cpp LIBRARIES furrow_preferences)
furrow_test_paths(preferences_test FURROW_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/resources/examples)
# installLanguage() reads Furrow's translations from :/i18n, where the application bundles
# them: the test bundles the same compiled files.
set(preferences_test_qm_files ${FURROW_QM_DIR}/furrow_en.qm ${FURROW_QM_DIR}/furrow_bg.qm ${FURROW_QM_DIR}/furrow_zh_TW.qm)
set_source_files_properties(${preferences_test_qm_files} PROPERTIES GENERATED TRUE)
qt_add_resources(preferences_test "preferences_test_translations"
    PREFIX "/i18n"
    BASE ${FURROW_QM_DIR}
    FILES ${preferences_test_qm_files}
)
add_dependencies(preferences_test furrow_lrelease)
