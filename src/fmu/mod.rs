//! The valve behind the fmi2 layer.
