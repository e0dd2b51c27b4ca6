"""BoxNet: arms on a grid of unit squares push colour boxes to adjacent squares and into same-colour targets."""

from csp.tasks.boxnet.task import Boxnet

__all__ = ["Boxnet"]
