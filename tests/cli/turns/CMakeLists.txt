# tests of furrow-cli turns
