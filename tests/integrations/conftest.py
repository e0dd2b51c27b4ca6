"""inspect_ai keeps traces, sample buffers and caches under the user's data and cache folders (platformdirs):
point both at a fresh temporary folder before inspect_ai is imported, so these tests stay out of HOME."""

import os
import tempfile

_root = tempfile.mkdtemp(prefix="csp-inspect-home-")
os.environ.setdefault("XDG_DATA_HOME", os.path.join(_root, "data"))
os.environ.setdefault("XDG_CACHE_HOME", os.path.join(_root, "cache"))
