# tests of furrow-cli validate
