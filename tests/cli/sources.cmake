list(APPEND CLI_TEST_SOURCES cli/test_cli_corrupt.cpp fuzz/corrupt_corpus.cpp)
