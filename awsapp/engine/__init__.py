"""The AWS engine: pure Python/numpy (numba-compiled kernels), no Qt anywhere below here.

The modules that define kernels take numba's `njit` from awsapp/kernel_cache.py, which
points numba's cache at a folder keyed on the kernels' sources before any kernel is
defined; importing this package or its plain modules (inputs, settings) does not import
numba."""
