// Removed once the first real I/O source exists (a static library needs one source).
