"""Faithful PDDL encodings of native task families, one module per family named as the family (`ENCODING`)."""
