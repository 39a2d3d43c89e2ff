# Unit, golden and robustness tests of the front end.
