//! `forearm_lqr.so`: the fmi3 entry points of the controller FMU.

forearm::export_fmi3!(forearm::fmi::lqr::LqrModel);
