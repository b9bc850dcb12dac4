gondola_component(gondola_pointing SOURCES azimuth_filter.cpp pointing_estimator.cpp LIBS Eigen3::Eigen)
