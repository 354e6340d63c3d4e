# tests/crosscheck
