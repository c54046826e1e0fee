# port tests
