#pragma once
// Every field a method outputs, declared once: its name in each output format, its dimensions
// and its meaning.  Methods fill a Snapshot by naming the descriptor (`s.add(fields::densities,
// rho)`); the HDF5, CSV and VTK writers take every name from it.  To output a new quantity, add
// one descriptor here and list it in `all`.
#include <array>
#include <string_view>

namespace particula {

/// Dimensions of a field as SWIFT records them in a dataset's "U_M exponent", "U_L exponent" and
/// "U_t exponent" attributes: the powers of mass, length and time.
struct Dimensions {
    float mass = 0;
    float length = 0;
    float time = 0;
};

/// The names and meaning of one output field.
struct FieldDescriptor {
    std::string_view hdf5_name;   ///< dataset under /PartType0 (SWIFT layout), e.g. "Densities"
    std::string_view csv_name;    ///< CSV column (also the HDF5 attribute CsvName), e.g. "rho";
                                  ///< for a vector, the prefix of its columns per axis
                                  ///< ("v": vx, vy, vz; "": x, y, z); empty for the IDs,
                                  ///< which CSV files do not hold
    std::string_view vtk_name;    ///< VTK point-data array (ParaView), e.g. "Density"
    Dimensions units;             ///< e.g. mass/length^3 is {1, -3, 0}
    std::string_view description; ///< the HDF5 attribute Description
    std::string_view yt_alias{};  ///< a soft link under the singular name yt 4.1's SPH field
                                  ///< table expects, where it differs ("Density")
};

namespace fields {

// Per-particle vectors and identifiers, written by every method.
inline constexpr FieldDescriptor coordinates{
    "Coordinates", "", "Coordinates", {0, 1, 0},
    "Positions of the particles relative to Header/BoxOrigin"};
inline constexpr FieldDescriptor velocities{
    "Velocities", "v", "Velocity", {0, 1, -1}, "Velocities of the particles"};
inline constexpr FieldDescriptor particle_ids{
    "ParticleIDs", "", "ParticleID", {0, 0, 0}, "Unique IDs of the particles"};

// Scalars, one per particle.
inline constexpr FieldDescriptor masses{
    "Masses", "m", "Mass", {1, 0, 0}, "Masses of the particles"};
inline constexpr FieldDescriptor densities{
    "Densities", "rho", "Density", {1, -3, 0}, "Mass densities of the particles", "Density"};
inline constexpr FieldDescriptor internal_energies{"InternalEnergies",
                                                   "e",
                                                   "InternalEnergy",
                                                   {0, 2, -2},
                                                   "Specific internal energies of the particles",
                                                   "InternalEnergy"};
inline constexpr FieldDescriptor pressures{
    "Pressures", "p", "Pressure", {1, -1, -2}, "Pressures of the particles"};
inline constexpr FieldDescriptor smoothing_lengths{"SmoothingLengths",
                                                   "h",
                                                   "SmoothingLength",
                                                   {0, 1, 0},
                                                   "Smoothing lengths of the particles",
                                                   "SmoothingLength"};
inline constexpr FieldDescriptor viscosity_parameters{
    "ViscosityParameters", "alpha", "ViscosityParameters", {0, 0, 0},
    "Artificial viscosity parameters alpha of the particles"};
inline constexpr FieldDescriptor diffusion_parameters{
    "DiffusionParameters", "alpha_u", "DiffusionParameters", {0, 0, 0},
    "Artificial conductivity parameters alpha_u of the particles"};
inline constexpr FieldDescriptor jacobians{
    "Jacobians", "J", "Jacobians", {0, 0, 0}, "Jacobians dx/dx0 of the flow map"};
inline constexpr FieldDescriptor conserved_values{
    "Values", "u", "Value", {0, 0, 0}, "Values of the conserved scalar u"};
inline constexpr FieldDescriptor shock_flags{
    "ShockFlags", "shock", "ShockFlags", {0, 0, 0},
    "1 for shock particles (merged, or overtaken by a tracked shock), else 0"};
inline constexpr FieldDescriptor depths{
    "Heights", "depth", "Height", {0, 1, 0}, "Water depths h of the particles"};
inline constexpr FieldDescriptor bed_elevations{
    "Bathymetry", "b", "Bathymetry", {0, 1, 0}, "Bed elevations b at the particles"};

/// Every descriptor, for readers that meet a field by name.
inline constexpr std::array<const FieldDescriptor *, 15> all = {
    &coordinates,       &velocities,           &particle_ids,         &masses,
    &densities,         &internal_energies,    &pressures,            &smoothing_lengths,
    &viscosity_parameters, &diffusion_parameters, &jacobians,         &conserved_values,
    &shock_flags,       &depths,               &bed_elevations};

/// The descriptor whose HDF5 dataset is called `hdf5_name`, or nullptr.
constexpr const FieldDescriptor *find_hdf5(std::string_view hdf5_name) {
    for (const FieldDescriptor *f : all)
        if (f->hdf5_name == hdf5_name) return f;
    return nullptr;
}

} // namespace fields

} // namespace particula
