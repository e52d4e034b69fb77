// Partitioners side by side on the particles of a snapshot: the Morton curve cut by measured
// work that the distributed SPH solver uses, against Zoltan's recursive coordinate bisection
// (RCB), recursive inertial bisection (RIB) and Hilbert space-filling curve (HSFC), given the
// same work as weights.  For R parts it prints the work imbalance (largest part over the mean),
// the halo (the particles of other parts that a part's particles interact with, within
// support x max(h_i, h_j), as a fraction of the particles) both exactly and as the solver's
// bounding-box test chooses it, and the time each partitioner takes.
//
//   bench_partition SNAPSHOT.h5 [R ...]        (one process; Zoltan needs MPI initialised)
//
// Built when Zoltan is found (libtrilinos-zoltan-dev) with -DPARTICULA_BUILD_BENCH=ON.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>
#include <mpi.h>
#include <zoltan.h>

#include "distributed/cell_boxes.hpp"
#include "distributed/decomposition.hpp"
#include "particula/core/box.hpp"
#include "particula/core/vec.hpp"

using particula::Box;
using particula::Real;
using particula::Vec;

namespace {

constexpr Real support = 2; // the cubic spline's and the Wendland kernels' support, in h

struct Snapshot {
    int dimension = 0;
    std::vector<std::array<double, 3>> x;
    std::vector<double> h;
    std::array<double, 3> lo{}, size{}; ///< lo stays 0: the stored positions' box
    std::array<int, 3> periodic{};
};

void read_attr(hid_t obj, const char *name, hid_t type, void *out) {
    const hid_t a = H5Aopen(obj, name, H5P_DEFAULT);
    if (a < 0 || H5Aread(a, type, out) < 0)
        throw std::runtime_error(std::string("attribute ") + name);
    H5Aclose(a);
}

Snapshot read_snapshot(const std::string &path) {
    Snapshot s;
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) throw std::runtime_error("cannot open " + path);
    const hid_t header = H5Gopen(f, "Header", H5P_DEFAULT);
    read_attr(header, "Dimension", H5T_NATIVE_INT, &s.dimension);
    read_attr(header, "BoxSize", H5T_NATIVE_DOUBLE, s.size.data());
    // Positions are stored relative to Header/BoxOrigin, in [0, BoxSize) as SWIFT's are.
    H5Gclose(header);
    const hid_t rp = H5Gopen(f, "RuntimePars", H5P_DEFAULT);
    read_attr(rp, "PeriodicAxes", H5T_NATIVE_INT, s.periodic.data());
    H5Gclose(rp);
    const hid_t xs = H5Dopen(f, "PartType0/Coordinates", H5P_DEFAULT);
    const hid_t space = H5Dget_space(xs);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    s.x.resize(dims[0]);
    H5Dread(xs, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.x.data());
    H5Sclose(space);
    H5Dclose(xs);
    const hid_t hs = H5Dopen(f, "PartType0/SmoothingLength", H5P_DEFAULT);
    s.h.resize(dims[0]);
    H5Dread(hs, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.h.data());
    H5Dclose(hs);
    H5Fclose(f);
    return s;
}

template <int D>
struct Particles {
    Box<D> box;
    std::vector<Vec<D>> x;
    std::vector<Real> h;
    std::vector<std::uint64_t> work; ///< 1 + neighbours within support x h (gather)
    /// Pairs (i, j), i < j, within support x max(h_i, h_j).
    std::vector<std::array<std::uint32_t, 2>> pairs;
};

// All pairs within support x max(h_i, h_j) by a grid of cells a median radius wide, each
// particle searching as many layers of cells as its own radius needs.
template <int D>
Particles<D> neighbours(const Snapshot &s) {
    Vec<D> lo, hi;
    std::array<bool, D> per{};
    for (int a = 0; a < D; ++a) {
        lo[a] = s.lo[a];
        hi[a] = s.lo[a] + s.size[a];
        per[std::size_t(a)] = s.periodic[a] != 0;
    }
    Particles<D> p{Box<D>(lo, hi, per), {}, s.h, {}, {}};
    const std::size_t n = s.x.size();
    p.x.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        for (int a = 0; a < D; ++a) p.x[i][a] = s.x[i][a];
    std::vector<Real> sorted = s.h;
    std::nth_element(sorted.begin(), sorted.begin() + long(n / 2), sorted.end());
    const Real cell = support * sorted[n / 2];
    std::array<int, D> cells{};
    for (int a = 0; a < D; ++a) cells[std::size_t(a)] = std::max(1, int(p.box.length(a) / cell));
    auto cell_of = [&](const Vec<D> &x, int a) {
        const int c = int((x[a] - lo[a]) / p.box.length(a) * cells[std::size_t(a)]);
        return std::clamp(c, 0, cells[std::size_t(a)] - 1);
    };
    auto flat = [&](const std::array<int, D> &c) {
        std::size_t k = 0;
        for (int a = D - 1; a >= 0; --a)
            k = k * std::size_t(cells[std::size_t(a)]) + std::size_t(c[std::size_t(a)]);
        return k;
    };
    std::size_t total = 1;
    for (int c : cells) total *= std::size_t(c);
    std::vector<std::vector<std::uint32_t>> grid(total);
    for (std::size_t i = 0; i < n; ++i) {
        std::array<int, D> c{};
        for (int a = 0; a < D; ++a) c[std::size_t(a)] = cell_of(p.x[i], a);
        grid[flat(c)].push_back(std::uint32_t(i));
    }
    p.work.assign(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
        const Real r = support * p.h[i];
        std::array<int, D> c0{}, span{};
        for (int a = 0; a < D; ++a) {
            c0[std::size_t(a)] = cell_of(p.x[i], a);
            const Real width = p.box.length(a) / cells[std::size_t(a)];
            span[std::size_t(a)] =
                std::min(int(std::ceil(r / width)), (cells[std::size_t(a)] - 1) / 2);
        }
        std::array<int, D> o{};
        for (int a = 0; a < D; ++a) o[std::size_t(a)] = -span[std::size_t(a)];
        while (true) {
            std::array<int, D> c{};
            bool inside = true;
            for (int a = 0; a < D; ++a) {
                int q = c0[std::size_t(a)] + o[std::size_t(a)];
                const int m = cells[std::size_t(a)];
                if (per[std::size_t(a)])
                    q = ((q % m) + m) % m;
                else if (q < 0 || q >= m)
                    inside = false;
                c[std::size_t(a)] = q;
            }
            if (inside)
                for (std::uint32_t j : grid[flat(c)]) {
                    if (j == i) continue;
                    const Real d = norm(p.box.separation(p.x[i], p.x[j]));
                    if (d >= r) continue;
                    ++p.work[i];
                    // The pair once: from i if i's radius is the larger (ties: the lower index).
                    const Real rj = support * p.h[j];
                    if (r > rj || (r == rj && i < j)) p.pairs.push_back({std::uint32_t(i), j});
                }
            int a = 0;
            while (a < D && ++o[std::size_t(a)] > span[std::size_t(a)]) {
                o[std::size_t(a)] = -span[std::size_t(a)];
                ++a;
            }
            if (a == D) break;
        }
    }
    return p;
}

// The solver's rule (Decomposition::rebalance): the work summed in 2^16 buckets of the Morton
// curve, part r starting at the bucket where the running sum passes r/R of the total.
struct Cut {
    std::vector<int> part;
    std::vector<std::uint64_t> key_lo; ///< part r holds [key_lo[r], key_lo[r + 1]), 0 = the end
};

template <int D>
Cut morton_parts(const Particles<D> &p, int parts) {
    using particula::sph::distributed::key_bits;
    using particula::sph::distributed::morton_key;
    constexpr int bucket_bits = particula::sph::distributed::Decomposition::bucket_bits;
    constexpr int shift = D * key_bits<D> - bucket_bits;
    std::vector<std::uint64_t> keys(p.x.size()), hist(std::size_t(1) << bucket_bits, 0);
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        keys[i] = morton_key<D>(p.x[i], p.box);
        hist[keys[i] >> shift] += p.work[i];
    }
    std::uint64_t total = 0;
    for (auto w : hist) total += w;
    std::vector<std::uint64_t> first(std::size_t(parts), hist.size());
    first[0] = 0;
    std::uint64_t running = 0;
    int next = 1;
    for (std::size_t b = 0; b < hist.size() && next < parts; ++b) {
        while (next < parts && running * std::uint64_t(parts) >= total * std::uint64_t(next))
            first[std::size_t(next++)] = b;
        running += hist[b];
    }
    Cut cut;
    cut.part.resize(p.x.size());
    for (std::size_t i = 0; i < p.x.size(); ++i) {
        const std::uint64_t b = keys[i] >> shift;
        cut.part[i] = int(std::upper_bound(first.begin(), first.end(), b) - first.begin()) - 1;
    }
    for (std::size_t b : first)
        cut.key_lo.push_back(b >= hist.size() ? 0 : std::uint64_t(b) << shift);
    cut.key_lo.push_back(0);
    return cut;
}

template <int D>
struct ZoltanData {
    const Particles<D> *p;
};

template <int D>
std::vector<int> zoltan_parts(const Particles<D> &p, int parts, const char *method) {
    Zoltan_Struct *zz = Zoltan_Create(MPI_COMM_WORLD);
    Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
    Zoltan_Set_Param(zz, "LB_METHOD", method);
    Zoltan_Set_Param(zz, "NUM_GLOBAL_PARTS", std::to_string(parts).c_str());
    Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", "1");
    Zoltan_Set_Param(zz, "IMBALANCE_TOL", "1.01");
    Zoltan_Set_Param(zz, "RETURN_LISTS", "PARTS");
    ZoltanData<D> data{&p};
    Zoltan_Set_Num_Obj_Fn(
        zz,
        [](void *d, int *err) {
            *err = ZOLTAN_OK;
            return int(static_cast<ZoltanData<D> *>(d)->p->x.size());
        },
        &data);
    Zoltan_Set_Obj_List_Fn(
        zz,
        [](void *d, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int, float *w, int *err) {
            const Particles<D> &q = *static_cast<ZoltanData<D> *>(d)->p;
            for (std::size_t i = 0; i < q.x.size(); ++i) {
                gids[i] = lids[i] = ZOLTAN_ID_TYPE(i);
                w[i] = float(q.work[i]);
            }
            *err = ZOLTAN_OK;
        },
        &data);
    Zoltan_Set_Num_Geom_Fn(
        zz,
        [](void *, int *err) {
            *err = ZOLTAN_OK;
            return D;
        },
        &data);
    Zoltan_Set_Geom_Multi_Fn(
        zz,
        [](void *d, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dim, double *out,
           int *err) {
            const Particles<D> &q = *static_cast<ZoltanData<D> *>(d)->p;
            for (int k = 0; k < n; ++k)
                for (int a = 0; a < dim; ++a) out[k * dim + a] = q.x[lids[k]][a];
            *err = ZOLTAN_OK;
        },
        &data);
    int changes = 0, ngid = 0, nlid = 0, nimp = 0, nexp = 0;
    ZOLTAN_ID_PTR igid = nullptr, ilid = nullptr, egid = nullptr, elid = nullptr;
    int *iproc = nullptr, *ipart = nullptr, *eproc = nullptr, *epart = nullptr;
    if (Zoltan_LB_Partition(zz, &changes, &ngid, &nlid, &nimp, &igid, &ilid, &iproc, &ipart, &nexp,
                            &egid, &elid, &eproc, &epart) != ZOLTAN_OK)
        throw std::runtime_error(std::string("Zoltan ") + method + " failed");
    std::vector<int> part(p.x.size(), 0);
    for (int k = 0; k < nexp; ++k) part[elid[k]] = epart[k];
    Zoltan_LB_Free_Part(&igid, &ilid, &iproc, &ipart);
    Zoltan_LB_Free_Part(&egid, &elid, &eproc, &epart);
    Zoltan_Destroy(&zz);
    return part;
}

struct Quality {
    double imbalance = 0, halo = 0, halo_max = 0, halo_box = 0, halo_cells = -1;
};

// Distance from x to the box [lo, hi] under the periodic images.
template <int D>
Real box_distance(const Box<D> &box, const Vec<D> &x, const Vec<D> &lo, const Vec<D> &hi) {
    Real d2 = 0;
    for (int a = 0; a < D; ++a) {
        Real best = std::numeric_limits<Real>::infinity();
        const int images = box.periodic[std::size_t(a)] ? 1 : 0;
        for (int k = -images; k <= images; ++k) {
            const Real y = x[a] + k * box.length(a);
            best = std::min(best, y < lo[a] ? lo[a] - y : (y > hi[a] ? y - hi[a] : Real(0)));
        }
        d2 += best * best;
    }
    return std::sqrt(d2);
}

template <int D>
Quality quality(const Particles<D> &p, const std::vector<int> &part, int parts,
                const std::vector<std::uint64_t> *key_lo) {
    const std::size_t n = p.x.size();
    Quality q;
    std::vector<double> work(std::size_t(parts), 0);
    std::vector<std::size_t> own(std::size_t(parts), 0);
    for (std::size_t i = 0; i < n; ++i) {
        work[std::size_t(part[i])] += double(p.work[i]);
        ++own[std::size_t(part[i])];
    }
    double sum = 0, top = 0;
    for (double w : work) {
        sum += w;
        top = std::max(top, w);
    }
    q.imbalance = top / (sum / parts);
    // Exact halo: j in part p's halo if a particle of p pairs with it.
    std::vector<char> in(n * std::size_t(parts), 0);
    for (const auto &pr : p.pairs) {
        const int a = part[pr[0]], b = part[pr[1]];
        if (a == b) continue;
        in[std::size_t(pr[1]) * std::size_t(parts) + std::size_t(a)] = 1;
        in[std::size_t(pr[0]) * std::size_t(parts) + std::size_t(b)] = 1;
    }
    std::vector<std::size_t> halo(std::size_t(parts), 0);
    for (std::size_t i = 0; i < n; ++i)
        for (int r = 0; r < parts; ++r)
            halo[std::size_t(r)] += in[i * std::size_t(parts) + std::size_t(r)];
    std::size_t total = 0;
    for (int r = 0; r < parts; ++r) {
        total += halo[std::size_t(r)];
        q.halo_max =
            std::max(q.halo_max, double(halo[std::size_t(r)]) /
                                     double(std::max<std::size_t>(own[std::size_t(r)], 1)));
    }
    q.halo = double(total) / double(n);
    // The solver's test: every particle within max(W_r, support h_j) of part r's bounding box,
    // W_r = support x the largest h of r.
    std::vector<Vec<D>> lo(static_cast<std::size_t>(parts)), hi(static_cast<std::size_t>(parts));
    std::vector<Real> reach_of(std::size_t(parts), 0);
    for (int r = 0; r < parts; ++r)
        for (int a = 0; a < D; ++a) {
            lo[std::size_t(r)][a] = std::numeric_limits<Real>::infinity();
            hi[std::size_t(r)][a] = -std::numeric_limits<Real>::infinity();
        }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t r = std::size_t(part[i]);
        for (int a = 0; a < D; ++a) {
            lo[r][a] = std::min(lo[r][a], p.x[i][a]);
            hi[r][a] = std::max(hi[r][a], p.x[i][a]);
        }
        reach_of[r] = std::max(reach_of[r], support * p.h[i]);
    }
    std::size_t boxed = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int r = 0; r < parts; ++r)
            if (r != part[i] &&
                box_distance(p.box, p.x[i], lo[std::size_t(r)], hi[std::size_t(r)]) <
                    std::max(reach_of[std::size_t(r)], support * p.h[i]))
                ++boxed;
    q.halo_box = double(boxed) / double(n);
    if (!key_lo) return q;
    // The same test against the boxes of each part's Morton cells (at most 32 per part), each
    // with its own reach.
    std::vector<std::vector<particula::sph::distributed::Region<D>>> cells(
        static_cast<std::size_t>(parts));
    for (int r = 0; r < parts; ++r) {
        std::vector<Vec<D>> mine;
        std::vector<Real> radius;
        for (std::size_t i = 0; i < n; ++i)
            if (part[i] == r) {
                mine.push_back(p.x[i]);
                radius.push_back(support * p.h[i]);
            }
        cells[std::size_t(r)] = particula::sph::distributed::cell_boxes<D>(
            mine, radius, mine.size(), p.box, (*key_lo)[std::size_t(r)],
            (*key_lo)[std::size_t(r) + 1], 32);
    }
    std::size_t celled = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (int r = 0; r < parts; ++r) {
            if (r == part[i]) continue;
            for (const auto &b : cells[std::size_t(r)])
                if (box_distance(p.box, p.x[i], b.lo, b.hi) < std::max(b.reach, support * p.h[i])) {
                    ++celled;
                    break;
                }
        }
    q.halo_cells = double(celled) / double(n);
    return q;
}

template <int D>
void compare(const Snapshot &s, const std::vector<int> &counts) {
    const Particles<D> p = neighbours<D>(s);
    std::printf("%zu particles, %zu pairs, %dD\n", p.x.size(), p.pairs.size(), D);
    std::printf("%-8s %3s %10s %10s %10s %10s %10s %10s\n", "method", "R", "imbalance", "halo",
                "halo_max", "halo_box", "halo_cells", "time_ms");
    for (int parts : counts) {
        for (const char *m : {"MORTON", "RCB", "RIB", "HSFC"}) {
            std::vector<double> times;
            const bool morton = std::string(m) == "MORTON";
            Cut cut;
            for (int rep = 0; rep < 5; ++rep) {
                const auto t0 = std::chrono::steady_clock::now();
                if (morton)
                    cut = morton_parts<D>(p, parts);
                else
                    cut.part = zoltan_parts<D>(p, parts, m);
                times.push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                        .count());
            }
            std::sort(times.begin(), times.end());
            const Quality q = quality<D>(p, cut.part, parts, morton ? &cut.key_lo : nullptr);
            std::printf("%-8s %3d %10.4f %10.4f %10.4f %10.4f %10.4f %10.2f\n", m, parts,
                        q.imbalance, q.halo, q.halo_max, q.halo_box, q.halo_cells, times[2]);
        }
    }
}

} // namespace

int main(int argc, char **argv) {
    MPI_Init(&argc, &argv);
    float version = 0;
    Zoltan_Initialize(argc, argv, &version);
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_partition SNAPSHOT.h5 [R ...]\n");
        return 2;
    }
    std::vector<int> counts;
    for (int k = 2; k < argc; ++k) counts.push_back(std::stoi(argv[k]));
    if (counts.empty()) counts = {2, 3, 4, 8};
    try {
        const Snapshot s = read_snapshot(argv[1]);
        if (s.dimension == 1) compare<1>(s, counts);
        if (s.dimension == 2) compare<2>(s, counts);
        if (s.dimension == 3) compare<3>(s, counts);
    } catch (const std::exception &e) {
        std::fprintf(stderr, "bench_partition: %s\n", e.what());
        MPI_Finalize();
        return 1;
    }
    MPI_Finalize();
    return 0;
}
