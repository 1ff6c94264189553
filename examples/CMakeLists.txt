# Small programs that show the library in use; each is also run as a test.
