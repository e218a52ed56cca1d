// Owner of the tests' precompiled header (tests/CMakeLists.txt); no tests.
