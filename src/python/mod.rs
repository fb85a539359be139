//! The Python module `little_planet`: the pyo3 bindings (`bindings`, feature `python`), what
//! they keep between a frame handler's calls (`kept`). Their calls and stub come from
//! `crate::calls`.

#[cfg(feature = "python")]
mod bindings;
// Compiled for the unit tests too, which run without the feature.
#[cfg(any(feature = "python", test))]
mod kept;
