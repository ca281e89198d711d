"""The paper's published numbers, for side-by-side comparison in the notebooks.

Tables 3, 4 and 5 of "Dynamic analysis of Baja-type vehicle subjected to excitation by
irregular road profile", as printed. (The tests keep their own copy on purpose.)
"""

import numpy as np

TABLE_3 = {
    "analytical": np.array([-0.5160, -0.0438, -0.7969, 0.4335]),
    "numerical": np.array([-0.5160, -0.0438, -0.7968, 0.4334]),
    "difference_percent": np.array([0.0063, 0.0190, 0.0080, 0.0159]),
}
"""Table 3: 4-DoF displacements at t = 5 s (the paper's own 4-DoF system is not given)."""

TABLE_4 = np.array([1.7452, 3.2094, 3.3004, 3.6689, 11.9282, 11.9953, 14.2103, 14.2121])
"""Table 4: natural frequencies f1..f8 of the Baja car in Hz."""

TABLE_5 = np.array(
    [
        [0.9291, -0.5170, 0.0928, 0.0165, 0.0000, -0.0007, 0.0006, 0.0000],
        [0.3151, 0.6445, -0.1123, -0.0141, -0.0000, 0.0209, -0.0230, -0.0006],
        [0.0041, -0.3441, -0.9022, -0.0025, -0.0000, -0.0582, -0.0462, -0.0012],
        [0.0098, -0.0611, 0.0143, -0.9180, -0.0596, 0.0001, 0.0020, -0.0753],
        [0.0872, 0.2581, 0.1895, -0.1832, 0.7039, -0.7060, -0.0103, 0.0300],
        [0.0836, 0.2814, 0.1840, 0.1761, -0.7047, -0.7052, -0.0087, -0.0304],
        [0.1043, 0.1706, -0.2211, 0.2091, 0.0465, -0.0147, 0.7249, -0.6852],
        [0.1086, 0.1425, -0.2145, -0.2201, -0.0466, -0.0146, 0.6868, 0.7232],
    ]
)
"""Table 5: mode shapes C1..C8 (columns) over z1..z8 (rows), unit 2-norm."""
