target_sources(furrow_core PRIVATE
    problem.h
    field.h field.cpp
    machine.h machine.cpp
    plan_settings.h plan_settings.cpp
    names.h names.cpp
    presets.h presets.cpp
    project.h
    timing.h timing.cpp
)
