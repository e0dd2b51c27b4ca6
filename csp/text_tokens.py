"""A rough token count for text where no tokenizer is at hand (none is fetched offline)."""

from __future__ import annotations

# Text per token, as a rough rule for English and code: the oracle's token counts, and the cost estimates
# made before any call, use it.
CHARS_PER_TOKEN = 4
