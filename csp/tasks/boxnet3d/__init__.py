"""BoxNet in 3D (`boxnet3d`): arms in a row move colour boxes into same-colour bowls via border zones."""

from csp.tasks.boxnet3d.task import Boxnet3dTask

__all__ = ["Boxnet3dTask"]
