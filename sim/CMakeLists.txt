gondola_component(gondola_sim SOURCES
  elevation_geometry.cpp
  fast_integrator.cpp
  gondola_plant.cpp
  gondola_plant_parameters.cpp
  gyro_model.cpp
  fix_sensor_model.cpp
  plant_model.cpp
  reference_integrator.cpp
  state_nvector.cpp
  sundials_support.cpp)
target_link_libraries(gondola_sim PRIVATE SUNDIALS::arkode SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
