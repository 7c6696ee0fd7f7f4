# tests of geometry
