# tests of furrow-cli plan
