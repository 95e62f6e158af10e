//! `forearm_lqr.so`: the fmi3 and fmi2 entry points of the controller FMU (one binary for
//! forearm_lqr.fmu and forearm_lqr_fmi2.fmu).

forearm::export_fmi3!(forearm::fmi::lqr::LqrModel);
forearm::export_fmi2!(forearm::fmi::lqr::LqrModel);
