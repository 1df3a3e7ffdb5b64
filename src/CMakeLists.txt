# Components, dependencies pointing one way: core <- kernels, analysis, io, nbody <- sph, gravity
# <- sim <- app.
orbita_component(core DEPS Eigen3::Eigen fmt::fmt toml11::toml11)
orbita_component(io DEPS orbita::core PRIVATE_DEPS hdf5::hdf5)
orbita_component(nbody DEPS orbita::core OpenMP::OpenMP_CXX)
orbita_component(kernels DEPS orbita::core)
orbita_component(analysis DEPS orbita::core)
orbita_component(sph DEPS orbita::core orbita::kernels OpenMP::OpenMP_CXX)
orbita_component(gravity DEPS orbita::core orbita::kernels OpenMP::OpenMP_CXX)
orbita_component(sim DEPS orbita::io orbita::nbody orbita::sph orbita::gravity)
