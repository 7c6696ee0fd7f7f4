# tests of turns
