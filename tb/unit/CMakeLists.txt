# Catch2 unit tests of the golden reference.
