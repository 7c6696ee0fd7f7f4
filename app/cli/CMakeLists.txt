# SPDX-License-Identifier: GPL-3.0-or-later
qt_add_executable(furrow-cli
    main.cpp
    cli_common.h cli_common.cpp
    validate_command.cpp
    turns_command.cpp
    plan_command.cpp
    import_command.cpp
    batch_command.cpp
    report_output.h report_output.cpp
)
target_link_libraries(furrow-cli PRIVATE furrow_core furrow_text Qt6::Core)
# --report-pdf paints with the window's report module, so only where the GUI is built.
if(FURROW_BUILD_GUI AND TARGET furrow_report)
    target_link_libraries(furrow-cli PRIVATE furrow_report)
    target_compile_definitions(furrow-cli PRIVATE FURROW_CLI_REPORTS)
    # English plural forms ("6 corners") for the report, from the compiled translation.
    set(furrow_cli_qm ${PROJECT_BINARY_DIR}/translations/furrow_en.qm)
    set_source_files_properties(${furrow_cli_qm} PROPERTIES GENERATED TRUE)
    qt_add_resources(furrow-cli "furrow_cli_translations"
        PREFIX "/i18n"
        BASE ${PROJECT_BINARY_DIR}/translations
        FILES ${furrow_cli_qm}
    )
    add_dependencies(furrow-cli furrow_lrelease)
endif()
set_target_properties(furrow-cli PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
install(TARGETS furrow-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
