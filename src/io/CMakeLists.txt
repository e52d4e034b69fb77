particula_add_module(NAME io DEPENDS particula::core particula::expr toml11::toml11 fmt::fmt
                     hdf5::hdf5)
