"""An independent test oracle of the valve: docs/model.md's equations written again in Python
from the text alone (not from the Rust code), so that a wrong term in the FMU fails a test.

- `params`: the parameters by name, from the FMU's modelDescription.xml start values;
- `valve`: the flow laws, areas, forces and the eight derivatives (docs/model.md sections 3-7);
- `samples`: random states and inputs over the contact regions, signs and near-zero pressure
  differences, at which test_oracle_rhs.py compares the oracle with the FMU;
- `integrate`: the equations integrated by SciPy's Radau over piecewise-linear inputs (S1, S3);
- `steady`: steady states on the rising, falling and friction-free branches, and the
  precompression of a set pressure p_set (catalogue curves for test_calibrate.py).
"""
