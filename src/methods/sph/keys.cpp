// The SPH key table.  The defaults of the run-time choices are the member initialisers of
// Settings (settings.hpp), read here; the keys of the initial data have theirs here.
#include "particula/methods/sph/keys.hpp"

#include <cmath>

#include "particula/kernels/kernels.hpp"

namespace particula::sph {

const io::EnumNames<Scheme> &scheme_names() {
    // "lecture" is kept as another name of the symmetric scheme.
    static const io::EnumNames<Scheme> names{{Scheme::gradh, "gradh"},
                                             {Scheme::monaghan_1992, "monaghan_1992"},
                                             {Scheme::monaghan_1992, "lecture"}};
    return names;
}

const io::EnumNames<Density> &density_names() {
    static const io::EnumNames<Density> names{{Density::summation, "summation"},
                                              {Density::continuity, "continuity"}};
    return names;
}

const io::EnumNames<SmoothingLength> &smoothing_length_names() {
    static const io::EnumNames<SmoothingLength> names{{SmoothingLength::adaptive, "adaptive"},
                                                      {SmoothingLength::fixed, "fixed"}};
    return names;
}

const io::EnumNames<EnergyForm> &energy_form_names() {
    static const io::EnumNames<EnergyForm> names{{EnergyForm::own, "own"},
                                                 {EnergyForm::neighbour, "neighbour"}};
    return names;
}

const io::EnumNames<Eos> &eos_names() {
    static const io::EnumNames<Eos> names{{Eos::ideal, "ideal"}, {Eos::isothermal, "isothermal"}};
    return names;
}

const io::EnumNames<ViscositySwitch> &viscosity_switch_names() {
    static const io::EnumNames<ViscositySwitch> names{
        {ViscositySwitch::none, "none"},
        {ViscositySwitch::morris_monaghan, "morris_monaghan"},
        {ViscositySwitch::cullen_dehnen, "cullen_dehnen"}};
    return names;
}

const io::EnumNames<bool> &conductivity_switch_names() {
    static const io::EnumNames<bool> names{{false, "none"}, {true, "price_2008"}};
    return names;
}

const io::EnumNames<TimeSteps> &time_steps_names() {
    static const io::EnumNames<TimeSteps> names{{TimeSteps::global, "global"},
                                                {TimeSteps::individual, "individual"}};
    return names;
}

const io::EnumNames<Boundary> &boundary_names() {
    static const io::EnumNames<Boundary> names{
        {Boundary::periodic, "periodic"}, {Boundary::wall, "walls"}, {Boundary::open, "open"}};
    return names;
}

const io::EnumNames<Lattice> &lattice_names() {
    static const io::EnumNames<Lattice> names{
        {Lattice::cubic, "cubic"}, {Lattice::bcc, "bcc"}, {Lattice::relaxed, "relaxed"}};
    return names;
}

const io::EnumNames<Contrast> &contrast_names() {
    static const io::EnumNames<Contrast> names{{Contrast::spacing, "spacing"},
                                               {Contrast::mass, "mass"}};
    return names;
}

namespace {

using io::Bounds;
using io::Key;
using io::KeyValue;
using io::KeyValues;

int dimension(const KeyValues &v) { return int(v.integer("domain.dimension")); }
std::string kind(const KeyValues &v) { return v.string("initial.kind"); }

// In 1D a B-spline with knot spacing h sums to one on a lattice of spacing h, so h = dx leaves
// no lattice bias in the density of a uniform state (with eta = 1.2 the bias of 0.2% does not
// shrink with resolution and flattens convergence).
std::optional<KeyValue> default_eta(const KeyValues &v) {
    const kernels::KernelKind kernel = kernels::kernel_from_name(v.string("sph.kernel"));
    const bool bspline = kernel == kernels::kernel_kind<kernels::CubicSpline> ||
                         kernel == kernels::kernel_kind<kernels::QuinticSpline>;
    if (dimension(v) == 1 && bspline) return Real(1);
    return kernels::with_kernel<1>(kernel, [](auto k) { return decltype(k)::default_eta; });
}

// Default domains: tubes [-0.5, 0.5] x [0, 0.125]^(D-1) (from domain.lo), boxes [-0.5, 0.5]^D,
// Noh [-1, 1]^D, Gresho and Kelvin-Helmholtz [0, 1]^D.
std::optional<KeyValue> default_lo(const KeyValues &v) {
    const std::string k = kind(v);
    const Real lo = k == "noh" ? -1 : (k == "gresho" || k == "kelvin_helmholtz") ? 0 : -0.5;
    return std::vector<Real>(std::size_t(dimension(v)), lo);
}

std::optional<KeyValue> default_hi(const KeyValues &v) {
    const std::string k = kind(v);
    const Real hi = k == "noh" ? 1 : (k == "gresho" || k == "kelvin_helmholtz") ? 1 : 0.5;
    std::vector<Real> out(std::size_t(dimension(v)), hi);
    if (k == "riemann") {
        const auto lo = v.reals("domain.lo");
        for (std::size_t a = 1; a < out.size() && a < lo.size(); ++a) out[a] = lo[a] + 0.125;
    }
    return out;
}

std::vector<Key> settings_keys() {
    const Settings d;
    return {
        Key::choice("sph.scheme", scheme_names(), d.scheme)
            .doc("equations of motion: grad-h density-energy form, or the symmetric "
                 "kernel-average form of Monaghan (1992), the lecture's (alias lecture)"),
        Key::choice("sph.density", density_names(), d.density)
            .doc("density by kernel summation, or by the continuity equation"),
        Key::choice("sph.smoothing_length", smoothing_length_names(), d.smoothing)
            .doc("smoothing length: adaptive h = eta (m/rho)^(1/D), or one fixed global h"),
        Key::real("sph.h_fixed", d.h_fixed, Bounds::non_negative())
            .doc("the fixed h (0: the median h of the initial adaptive solve)")
            .used_when("sph.smoothing_length", {"fixed"}),
        Key::choice("sph.energy", energy_form_names(), std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return std::string(v.string("sph.scheme") == "gradh" ? "own" : "neighbour");
                },
                "own with gradh, neighbour with monaghan_1992")
            .doc("pressure term of the energy equation: own p_k/rho_k^2, or the neighbour's "
                 "p_i/rho_i^2 (the lecture's)"),
        Key::string("sph.kernel", "cubic")
            .doc(std::string("kernel: ") + std::string(kernels::kernel_names())),
        Key::real("sph.eta", std::nullopt, Bounds::between(0.8, 3))
            .default_by(default_eta, "1 in 1D with cubic or quintic, else the kernel's")
            .doc("h = eta (m/rho)^(1/D)"),
        Key::real("sph.h_tolerance", d.h_tolerance, Bounds::between(1e-14, 1e-2))
            .doc("relative Newton step that ends the h-rho solve"),
        Key::integer("sph.h_max_iterations", d.h_max_iterations, Bounds::between(5, 10000))
            .doc("iterations of the h-rho solve before it fails"),
        Key::choice("eos.kind", eos_names(), d.eos).doc("equation of state"),
        Key::real("eos.gamma", d.gamma, Bounds::above(1)).doc("adiabatic index"),
        Key::real("eos.sound_speed", d.sound_speed, Bounds::positive())
            .doc("isothermal sound speed")
            .used_when("eos.kind", {"isothermal"}),
        Key::real("sph.viscosity.alpha", d.alpha, Bounds::between(0, 10))
            .doc("artificial viscosity alpha (alpha_max with a switch)"),
        Key::real("sph.viscosity.beta", d.beta, Bounds::between(0, 10))
            .doc("v_sig = c_i + c_j - beta w_ij"),
        Key::choice("sph.viscosity.switch", viscosity_switch_names(), d.viscosity_switch)
            .doc("time-dependent alpha: none, Morris & Monaghan (1997), Cullen & Dehnen (2010)"),
        Key::real("sph.viscosity.alpha_min", d.alpha_min)
            .bounds_by(
                [](const KeyValues &v) {
                    return Bounds::between(0, v.real("sph.viscosity.alpha"));
                },
                "in [0, sph.viscosity.alpha]")
            .doc("floor of the switch")
            .used_unless("sph.viscosity.switch", {"none"}),
        Key::real("sph.viscosity.decay", d.decay_length, Bounds::between(0.01, 1))
            .doc("decay: tau = h / (decay c)")
            .used_unless("sph.viscosity.switch", {"none"}),
        Key::boolean("sph.viscosity.balsara", std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> { return dimension(v) > 1; },
                "true in 2D and 3D, false in 1D")
            .doc("Balsara (1995) shear limiter"),
        Key::real("sph.conductivity.alpha", d.alpha_u, Bounds::between(0, 10))
            .doc("artificial conductivity alpha_u (its maximum with the switch)"),
        Key::choice("sph.conductivity.switch", conductivity_switch_names(), d.conductivity_switch)
            .doc("time-dependent alpha_u: none, or Price (2008)"),
        Key::real("sph.conductivity.beta", d.conductivity_beta, Bounds::between(0, 10))
            .doc("growth rate beta_u of the switch")
            .used_when("sph.conductivity.switch", {"price_2008"}),
        Key::real("sph.cfl", d.cfl, Bounds::between(0.01, 1)).doc("Courant number"),
        Key::real("sph.force_factor", d.force_factor, Bounds::between(0.01, 1))
            .doc("C_force of dt < C_force sqrt(h/|a|)"),
        Key::real("sph.dt_max", d.dt_max, Bounds::positive()).doc("largest step"),
        Key::choice("sph.time_steps", time_steps_names(), d.time_steps)
            .doc("one global step, or individual steps on power-of-two bins (hierarchical)")
            .used_when("sph.density", {"summation"}),
        Key::integer("sph.time_bins", d.time_bins, Bounds::between(1, 48))
            .doc("individual steps: bins of block / 2^b, b = 0 .. time_bins - 1 (kept, unused, "
                 "with global steps, so that a case can switch with one key)")
            .used_when("sph.density", {"summation"}),
        Key::integer("sph.limiter", d.limiter, Bounds::between(0, 1 << 20))
            .doc("individual steps: largest ratio of neighbours' steps, a power of two (0: "
                 "no limiter; kept, unused, with global steps)")
            .used_when("sph.density", {"summation"}),
        Key::real("sph.limiter_jump", d.limiter_jump, Bounds::at_least(0))
            .doc("individual steps: a particle beside a neighbour whose pressure is more than "
                 "this factor above its own takes that neighbour's bin (0: off)")
            .used_when("sph.density", {"summation"}),
        Key::integer("sph.sort_every", d.sort_every, Bounds::between(0, 1000000))
            .doc("re-sort particles by cell every this many steps (0: never)"),
        Key::real("sph.verlet_skin", d.verlet_skin, Bounds::between(0, 1))
            .doc("skin of the density loop's Verlet lists, in kernel supports (0: no lists)"),
        Key::real("mpi.rebalance_imbalance", d.rebalance_imbalance, Bounds::between(1, 1000))
            .doc("distributed runs: share the particles out again when the largest work of a "
                 "rank exceeds the mean by this factor"),
    };
}

/// initial.left.* or initial.right.* of a shock tube.
std::vector<Key> state_keys(const std::string &side, Real rho, Real p) {
    const std::string prefix = "initial." + side;
    return {
        Key::real(prefix + ".rho", std::nullopt, Bounds::positive())
            .doc("density " + side + " of initial.x0")
            .used_when("initial.kind", {"riemann"})
            .example_value(rho),
        Key::real(prefix + ".v", 0.0)
            .doc("velocity " + side + " of initial.x0")
            .used_when("initial.kind", {"riemann"}),
        Key::real(prefix + ".p", std::nullopt, Bounds::non_negative())
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    if (v.string("eos.kind") == eos_names().name(Eos::ideal)) return std::nullopt;
                    return Real(0);
                },
                "required with eos.kind = ideal, else 0")
            .doc("pressure " + side + " of initial.x0")
            .used_when("initial.kind", {"riemann"})
            .example_value(p),
    };
}

std::vector<Key> case_keys() {
    const std::vector<std::string> from_file{"file"};
    std::vector<Key> out{
        Key::choice("initial.kind",
                    {"riemann", "sedov", "noh", "gresho", "kelvin_helmholtz", "expression", "file"},
                    std::nullopt)
            .doc("initial data (gresho and kelvin_helmholtz: 2D; expression: fields of x, y, z "
                 "on the lattice; file: a snapshot in the SWIFT layout)")
            .example_value(std::string("riemann")),
        Key::integer("particles.count", std::nullopt, Bounds::between(2, 1 << 24))
            .doc("resolution: particles along x in the left state of a tube, per unit length "
                 "for boxes, per side of the low-density region for kelvin_helmholtz")
            .used_unless("initial.kind", from_file)
            .example_value(std::int64_t(100)),
        Key::choice("particles.lattice", lattice_names(), Lattice::cubic)
            .doc("lattice: cubic, body-centred, or relaxed (a glass; initial.kind = expression)")
            .used_unless("initial.kind", from_file),
        Key::reals("domain.lo", std::nullopt)
            .default_by(default_lo, "-0.5 per axis (noh -1, gresho and kelvin_helmholtz 0)")
            .doc("lower corner, one value per axis")
            .used_unless("initial.kind", from_file),
        Key::reals("domain.hi", std::nullopt)
            .default_by(default_hi, "0.5 per axis (riemann: domain.lo + 0.125 across the "
                                    "tube, noh, gresho and kelvin_helmholtz 1)")
            .doc("upper corner, one value per axis")
            .used_unless("initial.kind", from_file),
        Key::choice("domain.boundary", boundary_names(), std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    const std::string k = kind(v);
                    return std::string(k == "riemann" ? "walls" : k == "noh" ? "open" : "periodic");
                },
                "walls for riemann, open for noh, else periodic")
            .doc("along x for tubes (the other axes periodic); file: the axes the file does "
                 "not mark periodic; else every axis"),
    };
    for (auto &k : state_keys("left", 1, 1)) out.push_back(std::move(k));
    for (auto &k : state_keys("right", 0.125, 0.1)) out.push_back(std::move(k));
    return out;
}

std::vector<Key> blast_keys() {
    const std::vector<std::string> blasts{"sedov", "noh"};
    return {
        Key::real("initial.x0", std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return 0.5 * (v.reals("domain.lo")[0] + v.reals("domain.hi")[0]);
                },
                "mid-tube")
            .bounds_by(
                [](const KeyValues &v) {
                    return Bounds{v.reals("domain.lo")[0], v.reals("domain.hi")[0], true, true};
                },
                "inside the domain along x")
            .doc("position of the interface")
            .used_when("initial.kind", {"riemann"}),
        Key::choice("particles.contrast", contrast_names(), Contrast::spacing)
            .doc("density contrasts by spacing (equal masses) or by mass (one lattice)")
            .used_when("initial.kind", {"riemann", "kelvin_helmholtz"}),
        Key::real("initial.energy", 1.0, Bounds::positive())
            .doc("blast energy")
            .used_when("initial.kind", {"sedov"}),
        Key::real("initial.rho", 1.0, Bounds::positive())
            .doc("density")
            .used_when("initial.kind", {"sedov", "noh", "gresho"}),
        Key::real("initial.p0", 1e-6, Bounds::non_negative())
            .doc("background pressure")
            .used_when("initial.kind", blasts),
        Key::real("initial.p0", 0.0, Bounds::non_negative())
            .doc("pressure offset of the vortex")
            .used_when("initial.kind", {"gresho"}),
        Key::real("initial.speed", 1.0, Bounds::positive())
            .doc("inflow speed")
            .used_when("initial.kind", {"noh"}),
    };
}

std::vector<Key> kelvin_helmholtz_keys() {
    const std::vector<std::string> kh{"kelvin_helmholtz"};
    return {
        Key::real("initial.rho_inner", 2.0, Bounds::positive())
            .doc("density of the strip |y - 0.5| < 0.25")
            .used_when("initial.kind", kh),
        Key::real("initial.rho_outer", 1.0, Bounds::positive())
            .doc("density outside the strip")
            .used_when("initial.kind", kh),
        Key::real("initial.p", 2.5, Bounds::positive())
            .doc("pressure")
            .used_when("initial.kind", kh),
        Key::real("initial.speed", 0.5).doc("vx = +-speed").used_when("initial.kind", kh),
        Key::real("initial.amplitude", 0.1)
            .doc("amplitude of the vy seed")
            .used_when("initial.kind", kh),
        Key::real("initial.sigma", 0.05 / std::sqrt(2.0), Bounds::positive())
            .doc("width of the vy seed about the interfaces")
            .used_when("initial.kind", kh),
        Key::real("initial.smoothing", 0.0, Bounds::between(0, 0.1))
            .doc("length L of McNally et al.'s ramps (0: sharp interfaces)")
            .used_when("initial.kind", kh),
    };
}

/// initial.kind = "expression" (fields of x, y, z) and "file" (a snapshot).
std::vector<Key> own_initial_keys() {
    const std::vector<std::string> by_expression{"expression"};
    const std::vector<std::string> coordinates{"x", "y", "z"};
    return {
        Key::expression("initial.density", coordinates, std::nullopt)
            .doc("density rho(x, y, z) > 0; each particle's mass is rho V / N")
            .used_when("initial.kind", by_expression)
            .example_value(std::string("1")),
        Key::expression("initial.vx", coordinates, "0")
            .doc("velocity along x")
            .used_when("initial.kind", by_expression),
        Key::expression("initial.vy", coordinates, "0")
            .doc("velocity along y")
            .used_when("initial.kind", by_expression)
            .used_when("domain.dimension", {"2", "3"}),
        Key::expression("initial.vz", coordinates, "0")
            .doc("velocity along z")
            .used_when("initial.kind", by_expression)
            .used_when("domain.dimension", {"3"}),
        Key::expression("initial.pressure", coordinates, std::nullopt)
            .doc("pressure p(x, y, z) >= 0")
            .used_when("initial.kind", by_expression)
            .used_when("eos.kind", {"ideal"})
            .used_unless_given("initial.internal_energy")
            .example_value(std::string("1")),
        Key::expression("initial.internal_energy", coordinates, std::nullopt)
            .optional_key("from initial.pressure")
            .doc("specific internal energy u(x, y, z) >= 0, instead of initial.pressure")
            .used_when("initial.kind", by_expression)
            .used_when("eos.kind", {"ideal"}),
        Key::string("initial.file", std::nullopt)
            .doc("HDF5 snapshot in the SWIFT layout: a particula snapshot or a SWIFT initial "
                 "condition file (Coordinates, Velocities, Masses, InternalEnergy, "
                 "SmoothingLength, ParticleIDs)")
            .used_when("initial.kind", {"file"})
            .example_value(std::string("ic.h5")),
    };
}

} // namespace

const io::KeyTable &keys() {
    static const io::KeyTable table("sph", [] {
        std::vector<Key> all{
            Key::integer("domain.dimension", 1, Bounds::between(1, 3)).doc("dimension of the run")};
        for (auto *part :
             {settings_keys, case_keys, blast_keys, kelvin_helmholtz_keys, own_initial_keys})
            for (auto &k : part()) all.push_back(std::move(k));
        return all;
    }());
    return table;
}

} // namespace particula::sph
