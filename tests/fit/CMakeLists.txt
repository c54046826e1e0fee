# fit tests
