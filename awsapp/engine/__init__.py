"""The AWS engine: pure Python/numpy (numba-compiled kernels), no Qt anywhere below here.

Importing it first points numba's cache at a folder keyed on the kernels' sources
(awsapp/kernel_cache.py), before any kernel below is defined."""

from awsapp.kernel_cache import use_keyed_cache

use_keyed_cache()
