//! `forearm_reference.so`: the fmi3 and fmi2 entry points of the reference FMU (one binary for
//! forearm_reference.fmu and forearm_reference_fmi2.fmu).

forearm::export_fmi3!(forearm::fmi::reference::ReferenceModel);
forearm::export_fmi2!(forearm::fmi::reference::ReferenceModel);
