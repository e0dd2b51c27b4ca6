"""A consistent renaming of words to nonsense words, applied to text in both directions."""

from __future__ import annotations

import random
import re
from collections.abc import Iterable

from pydantic import BaseModel

_WORD = re.compile(r"[A-Za-z]+")
_ONSETS = ("b", "bl", "br", "d", "dr", "f", "fl", "fr", "g", "gl", "gr", "k", "kl", "kr", "m", "n", "p", "pl",
           "pr", "sk", "sl", "sn", "sp", "st", "t", "tr", "v", "z", "zh", "j", "w", "qu")
_VOWELS = ("a", "e", "i", "o", "u", "ai", "ei", "ou", "oo")
_CODAS = ("", "", "n", "r", "l", "k", "x", "z", "m", "sh", "th", "rb", "lf", "nd")
# Words a renaming must never produce: they carry meaning in answers (JSON, Python) or in English.
_RESERVED = {"true", "false", "null", "none", "nan", "step", "from", "to", "and", "or", "not", "in", "is", "if",
             "for", "while", "def", "print", "import", "return", "lambda", "class", "with", "as"}
_SUFFIXES = ("es", "s")


def cased_like(pattern: str, word: str) -> str:
    """`word` in the letter case of `pattern` (UPPER, Capitalised or lower)."""
    if len(pattern) > 1 and pattern.isupper():
        return word.upper()
    if pattern[:1].isupper():
        return word[:1].upper() + word[1:]
    return word.lower()


def _nonsense(rng: random.Random) -> str:
    return "".join(rng.choice(_ONSETS) + rng.choice(_VOWELS) for _ in range(rng.choice((2, 2, 3)))) + rng.choice(_CODAS)


class Lexicon(BaseModel):
    """Plain word -> nonsense word; one-letter words match case-sensitively, others in any case."""

    words: dict[str, str]

    @classmethod
    def draw(cls, words: Iterable[str], seed: str, avoid: Iterable[str] = ()) -> Lexicon:
        """Nonsense words for `words`, deterministic from `seed`, none equal to a word of `avoid`."""
        rng = random.Random(seed)
        taken = {w.lower() for w in avoid} | _RESERVED
        plain = sorted(dict.fromkeys(words), key=lambda w: (w.lower(), w))
        taken |= {w.lower() for w in plain}
        out: dict[str, str] = {}
        chosen: set[str] = set()
        for word in plain:
            while True:
                cand = _nonsense(rng)
                # Suffix forms must stay unambiguous: no drawn word is another plus "s" or "es".
                forms = {cand, *(cand + s for s in _SUFFIXES)}
                if forms & taken or any(cand == c + s or c == cand + s for c in chosen for s in _SUFFIXES):
                    continue
                if len(cand) < 4 or cand in chosen:
                    continue
                if any(cand.startswith(w.lower()) for w in plain if len(w) >= 3):
                    continue  # a word such as "putreik" would still read as "put"
                break
            chosen.add(cand)
            taken |= forms
            out[word] = cand.capitalize() if len(word) == 1 or word[:1].isupper() else cand
        return cls(words=out)

    # -- lookups ---------------------------------------------------------------------------
    def _plain_index(self) -> tuple[dict[str, str], dict[str, str]]:
        exact = {w: w for w in self.words if len(w) == 1}
        folded = {w.lower(): w for w in self.words if len(w) > 1}
        return exact, folded

    def plain_match(self, token: str) -> tuple[str, str] | None:
        """(declared plain word, suffix) when `token` is a plain word or its plural, else None."""
        exact, folded = self._plain_index()
        if token in exact:
            return exact[token], ""
        if token.lower() in folded:
            return folded[token.lower()], ""
        for suffix in _SUFFIXES:
            if token.lower().endswith(suffix) and token.lower()[: -len(suffix)] in folded:
                return folded[token.lower()[: -len(suffix)]], token[-len(suffix):]
        return None

    def _mystery_match(self, token: str) -> tuple[str, str] | None:
        back = {m.lower(): p for p, m in self.words.items()}
        if token.lower() in back:
            return back[token.lower()], ""
        for suffix in _SUFFIXES:
            if token.lower().endswith(suffix) and token.lower()[: -len(suffix)] in back:
                return back[token.lower()[: -len(suffix)]], token[-len(suffix):]
        return None

    # -- rewriting -------------------------------------------------------------------------
    def to_mystery(self, text: str) -> str:
        """`text` with every plain word (and plural) replaced by its nonsense word, letter case kept."""
        def swap(m: re.Match) -> str:
            hit = self.plain_match(m.group(0))
            if hit is None:
                return m.group(0)
            plain, suffix = hit
            stem = m.group(0)[: len(m.group(0)) - len(suffix)] if suffix else m.group(0)
            if stem == plain:
                return self.words[plain] + suffix  # the declared spelling maps to the declared nonsense
            return cased_like(stem, self.words[plain]) + suffix
        return _WORD.sub(swap, text)

    def to_plain(self, text: str) -> str:
        """`text` with every nonsense word mapped back to its plain word (the inverse of to_mystery)."""
        def swap(m: re.Match) -> str:
            hit = self._mystery_match(m.group(0))
            if hit is None:
                return m.group(0)
            plain, suffix = hit
            stem = m.group(0)[: len(m.group(0)) - len(suffix)] if suffix else m.group(0)
            if stem == self.words[plain]:
                return plain + suffix
            return cased_like(stem, plain) + suffix
        return _WORD.sub(swap, text)

    def plain_words_in(self, text: str) -> list[str]:
        """The plain words (or plurals) that occur in `text`, in order of appearance."""
        return [m.group(0) for m in _WORD.finditer(text) if self.plain_match(m.group(0)) is not None]
