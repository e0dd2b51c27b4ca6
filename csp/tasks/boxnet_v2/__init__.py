"""BoxNet, state-sequence form: boxes slide between adjacent cells `C{r},{c}` of a grid, one arm per cell."""

from csp.tasks.boxnet_v2.task import BoxnetV2

__all__ = ["BoxnetV2"]
