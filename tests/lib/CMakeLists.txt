# Library tests (label lib)
