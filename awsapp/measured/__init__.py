"""Measured reach: wrist positions from motion capture or planar traces, placed in the
engine's frame and compared with the calculated workspace (the 2007 paper's validation,
its section 2.3 and Fig. 2, made routine). No Qt: the command line, the window and the
report share it.
"""
