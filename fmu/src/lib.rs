//! # fmu — FMI 2.0 Co-Simulation export of the staged-propulsion model
//!
//! Wraps `staging::model` behind the FMI 2.0 C ABI (`fmi2Instantiate` … `fmi2FreeInstance`, state
//! save/restore and serialization), with the modelDescription.xml generated from the same variable
//! table the code uses.
