# SPDX-License-Identifier: GPL-3.0-or-later
# Furrow's translations. The .ts files are kept in git; the build only runs lrelease and
# bundles the .qm files into `furrow` (under :/i18n). To refresh the .ts files after
# changing strings: cmake --build <dir> --target update_translations
if(NOT FURROW_BUILD_GUI)
    return()
endif()

set(FURROW_TS_FILES
    ${CMAKE_CURRENT_SOURCE_DIR}/furrow_en.ts
    ${CMAKE_CURRENT_SOURCE_DIR}/furrow_bg.ts
    ${CMAKE_CURRENT_SOURCE_DIR}/furrow_zh_TW.ts
)

# Qt 6.4's qt_add_lupdate reads one target's sources; Furrow's strings live in several
# targets, so collect their sources (absolute, source tree only) and give them explicitly.
function(furrow_translatable_sources out_var)
    set(result "")
    foreach(target IN LISTS ARGN)
        get_target_property(directory ${target} SOURCE_DIR)
        get_target_property(sources ${target} SOURCES)
        foreach(source IN LISTS sources)
            if(source MATCHES "^\\$<")
                continue()
            endif()
            if(NOT IS_ABSOLUTE "${source}")
                set(source "${directory}/${source}")
            endif()
            if(source MATCHES "\\.(cpp|h)$" AND source MATCHES "^${PROJECT_SOURCE_DIR}/" AND EXISTS "${source}")
                list(APPEND result "${source}")
            endif()
        endforeach()
    endforeach()
    list(REMOVE_DUPLICATES result)
    set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

set(furrow_string_targets furrow_ui furrow_text furrow_workbench furrow furrow-cli)
foreach(part IN LISTS FURROW_UI_PARTS)
    if(TARGET furrow_${part})
        list(APPEND furrow_string_targets furrow_${part})
    endif()
endforeach()
furrow_translatable_sources(furrow_sources ${furrow_string_targets})
qt_add_lupdate(furrow
    TS_FILES ${FURROW_TS_FILES}
    SOURCES ${furrow_sources}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/core ${PROJECT_SOURCE_DIR}/ui
    OPTIONS -locations none -no-obsolete
)
qt_add_lrelease(furrow
    TS_FILES ${FURROW_TS_FILES}
    QM_FILES_OUTPUT_VARIABLE FURROW_QM_FILES
)
qt_add_resources(furrow "furrow_translations"
    PREFIX "/i18n"
    BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${FURROW_QM_FILES}
)
# Where the tests find the compiled translations.
set(FURROW_QM_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "Directory of the compiled .qm files")
