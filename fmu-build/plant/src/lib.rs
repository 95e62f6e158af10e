//! `forearm_plant.so`: the fmi3 and fmi2 entry points of the plant FMU (one binary for
//! forearm_plant.fmu and forearm_plant_fmi2.fmu).

forearm::export_fmi3!(forearm::fmi::plant::PlantModel);
forearm::export_fmi2!(forearm::fmi::plant::PlantModel);
