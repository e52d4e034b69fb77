#pragma once
// The keys of the SPH method and the names of its choices.
#include "particula/io/keys.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

const io::KeyTable &keys();
const io::EnumNames<Scheme> &scheme_names();
const io::EnumNames<Density> &density_names();
const io::EnumNames<SmoothingLength> &smoothing_length_names();
const io::EnumNames<EnergyForm> &energy_form_names();
const io::EnumNames<Eos> &eos_names();
const io::EnumNames<ViscositySwitch> &viscosity_switch_names();
/// sph.conductivity.switch: "none" (false), "price_2008" (true).
const io::EnumNames<bool> &conductivity_switch_names();
/// domain.boundary: "periodic", "walls", "open".
const io::EnumNames<TimeSteps> &time_steps_names();
const io::EnumNames<Boundary> &boundary_names();
const io::EnumNames<Lattice> &lattice_names();
const io::EnumNames<Contrast> &contrast_names();

} // namespace particula::sph
