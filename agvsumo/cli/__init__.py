"""The command line: the parser (:mod:`.main`), its commands, argument types and the text
report of a run."""
