"""Blocksworld: restack lettered blocks on a fixed set of stacks into alphabetical goal towers."""

from csp.tasks.blocksworld.task import Blocksworld

__all__ = ["Blocksworld"]
