# tests of planning
