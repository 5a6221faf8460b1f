"""The shipped models and domain libraries, installed with the package as data
(``uvcheck.models``; see ``uvcheck.shipped``)."""
