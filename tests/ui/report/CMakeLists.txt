# SPDX-License-Identifier: GPL-3.0-or-later
# The PDF report (ui/report): its pages read back with poppler-utils (pdfinfo, pdftotext,
# pdftoppm) against the plan core computes, in English and in Bulgarian.
furrow_add_test(report_test SOURCES report_test.cpp LIBRARIES furrow_report furrow_preferences)
# installLanguage() reads Furrow's translations from :/i18n, where the application bundles
# them: the test bundles the same compiled files.
set(report_test_qm_files ${FURROW_QM_DIR}/furrow_en.qm ${FURROW_QM_DIR}/furrow_bg.qm ${FURROW_QM_DIR}/furrow_zh_TW.qm)
set_source_files_properties(${report_test_qm_files} PROPERTIES GENERATED TRUE)
qt_add_resources(report_test "report_test_translations"
    PREFIX "/i18n"
    BASE ${FURROW_QM_DIR}
    FILES ${report_test_qm_files}
)
add_dependencies(report_test furrow_lrelease)
# furrow-cli plan --report-pdf, run as a user runs it.
add_dependencies(report_test furrow-cli)
