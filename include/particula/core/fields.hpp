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
    Dimensions units;             ///< e.g. mass/length^3 is {.mass = 1, .length = -3}
    std::string_view description; ///< the HDF5 attribute Description
    std::string_view yt_alias{};  ///< a soft link under the singular name yt 4.1's SPH field
                                  ///< table expects, where it differs ("Density")
};

namespace fields {

// Per-particle vectors and identifiers, written by every method.
inline constexpr FieldDescriptor coordinates{
    .hdf5_name = "Coordinates",
    .csv_name = "",
    .vtk_name = "Coordinates",
    .units = {.length = 1},
    .description = "Positions of the particles relative to Header/BoxOrigin"};
inline constexpr FieldDescriptor velocities{.hdf5_name = "Velocities",
                                            .csv_name = "v",
                                            .vtk_name = "Velocity",
                                            .units = {.length = 1, .time = -1},
                                            .description = "Velocities of the particles"};
inline constexpr FieldDescriptor particle_ids{.hdf5_name = "ParticleIDs",
                                              .csv_name = "",
                                              .vtk_name = "ParticleID",
                                              .units = {},
                                              .description = "Unique IDs of the particles"};

// Scalars, one per particle.
inline constexpr FieldDescriptor masses{.hdf5_name = "Masses",
                                        .csv_name = "m",
                                        .vtk_name = "Mass",
                                        .units = {.mass = 1},
                                        .description = "Masses of the particles"};
inline constexpr FieldDescriptor densities{.hdf5_name = "Densities",
                                           .csv_name = "rho",
                                           .vtk_name = "Density",
                                           .units = {.mass = 1, .length = -3},
                                           .description = "Mass densities of the particles",
                                           .yt_alias = "Density"};
inline constexpr FieldDescriptor internal_energies{
    .hdf5_name = "InternalEnergies",
    .csv_name = "e",
    .vtk_name = "InternalEnergy",
    .units = {.length = 2, .time = -2},
    .description = "Specific internal energies of the particles",
    .yt_alias = "InternalEnergy"};
inline constexpr FieldDescriptor pressures{.hdf5_name = "Pressures",
                                           .csv_name = "p",
                                           .vtk_name = "Pressure",
                                           .units = {.mass = 1, .length = -1, .time = -2},
                                           .description = "Pressures of the particles"};
inline constexpr FieldDescriptor smoothing_lengths{.hdf5_name = "SmoothingLengths",
                                                   .csv_name = "h",
                                                   .vtk_name = "SmoothingLength",
                                                   .units = {.length = 1},
                                                   .description =
                                                       "Smoothing lengths of the particles",
                                                   .yt_alias = "SmoothingLength"};
inline constexpr FieldDescriptor viscosity_parameters{
    .hdf5_name = "ViscosityParameters",
    .csv_name = "alpha",
    .vtk_name = "ViscosityParameters",
    .units = {},
    .description = "Artificial viscosity parameters alpha of the particles"};
inline constexpr FieldDescriptor diffusion_parameters{
    .hdf5_name = "DiffusionParameters",
    .csv_name = "alpha_u",
    .vtk_name = "DiffusionParameters",
    .units = {},
    .description = "Artificial conductivity parameters alpha_u of the particles"};
inline constexpr FieldDescriptor jacobians{.hdf5_name = "Jacobians",
                                           .csv_name = "J",
                                           .vtk_name = "Jacobians",
                                           .units = {},
                                           .description = "Jacobians dx/dx0 of the flow map"};
inline constexpr FieldDescriptor conserved_values{.hdf5_name = "Values",
                                                  .csv_name = "u",
                                                  .vtk_name = "Value",
                                                  .units = {},
                                                  .description =
                                                      "Values of the conserved scalar u"};
inline constexpr FieldDescriptor shock_flags{
    .hdf5_name = "ShockFlags",
    .csv_name = "shock",
    .vtk_name = "ShockFlags",
    .units = {},
    .description = "1 for shock particles (merged, or overtaken by a tracked shock), else 0"};
inline constexpr FieldDescriptor depths{.hdf5_name = "Heights",
                                        .csv_name = "depth",
                                        .vtk_name = "Height",
                                        .units = {.length = 1},
                                        .description = "Water depths h of the particles"};
inline constexpr FieldDescriptor bed_elevations{.hdf5_name = "Bathymetry",
                                                .csv_name = "b",
                                                .vtk_name = "Bathymetry",
                                                .units = {.length = 1},
                                                .description = "Bed elevations b at the particles"};

/// Every descriptor, for readers that meet a field by name.
inline constexpr std::array all = {&coordinates,
                                   &velocities,
                                   &particle_ids,
                                   &masses,
                                   &densities,
                                   &internal_energies,
                                   &pressures,
                                   &smoothing_lengths,
                                   &viscosity_parameters,
                                   &diffusion_parameters,
                                   &jacobians,
                                   &conserved_values,
                                   &shock_flags,
                                   &depths,
                                   &bed_elevations};

/// The descriptor whose HDF5 dataset is called `hdf5_name`, or nullptr.
constexpr const FieldDescriptor *find_hdf5(std::string_view hdf5_name) {
    for (const FieldDescriptor *f : all)
        if (f->hdf5_name == hdf5_name) return f;
    return nullptr;
}

} // namespace fields

} // namespace particula
