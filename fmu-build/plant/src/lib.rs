//! `forearm_plant.so`: the fmi3 entry points of the plant FMU.

forearm::export_fmi3!(forearm::fmi::plant::PlantModel);
