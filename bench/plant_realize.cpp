// Benchmark: a bare Simbody realize(Acceleration) of the plant's tree (Free + two Pins,
// uniform gravity, docs/model.md masses), with q and u written in place before each call, no
// C shim and no custom loads. Compare with plant_bench_deriv: the difference is the shim's
// cost (state mapping, loads). Run: build-plant/bin/plant_bench_realize [batches]
#include <Simbody.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace SimTK;

int main(int argc, char **argv)
{
    int nb = argc > 1 ? std::atoi(argv[1]) : 2000;
    if (nb < 10) nb = 10;
    try {
        for (int euler = 1; euler >= 0; euler--) {
            MultibodySystem system;
            SimbodyMatterSubsystem matter(system);
            GeneralForceSubsystem forces(system);
            Force::UniformGravity(forces, matter, Vec3(0, 0, 9.80665));
            Body::Rigid air(
                MassProperties(9295, Vec3(0), Inertia(12875, 75674, 85552, 0, -1331, 0)));
            Body::Rigid gimb(MassProperties(
                12, Vec3(-0.05, 0, 0.04),
                Inertia(0.25, 0.30, 0.35).shiftFromMassCenter(Vec3(-0.05, 0, 0.04), 12)));
            Body::Rigid ant(MassProperties(
                9, Vec3(0.06, 0, 0.01),
                Inertia(0.60, 0.32, 0.32).shiftFromMassCenter(Vec3(0.06, 0, 0.01), 9)));
            MobilizedBody::Free B(matter.Ground(), air);
            MobilizedBody::Pin G(B, Transform(Vec3(5.8, 0, 0.4)), gimb, Transform());
            MobilizedBody::Pin A(G, Transform(Rotation(-Pi / 2, XAxis)), ant,
                                 Transform(Rotation(-Pi / 2, XAxis)));
            State s = system.realizeTopology();
            matter.setUseEulerAngles(s, euler != 0);
            system.realizeModel(s);
            const int nq = s.getNQ(), nu = s.getNU(); // slots in the State
            for (int i = 0; i < nq; i++)
                s.updQ()[i] = 0.1 * (i + 1);
            system.realize(s, Stage::Time);
            if (!euler) matter.normalizeQuaternions(s);
            const int qe = A.getFirstQIndex(s), ue = A.getFirstUIndex(s);
            for (int i = 0; i < nu; i++)
                s.updU()[i] = 0.05 * (i + 1);
            std::vector<double> batch(nb);
            double sink = 0;
            for (int b = 0; b < nb; b++) {
                auto t0 = std::chrono::steady_clock::now();
                for (int k = 0; k < 100; k++) {
                    Vector &q = s.updQ();
                    q[qe] += 1e-7; // a new state every call, as in an integrator
                    Vector &u = s.updU();
                    u[ue] += 1e-9;
                    system.realize(s, Stage::Acceleration);
                    sink += s.getUDot()[ue];
                }
                auto t1 = std::chrono::steady_clock::now();
                batch[b] = std::chrono::duration<double, std::micro>(t1 - t0).count() / 100.0;
            }
            std::sort(batch.begin(), batch.end());
            std::printf("bare Simbody realize(Acceleration), %s, %d x 100 calls:\n"
                        "  median %.3f us (min batch %.3f, 90th percentile %.3f; checksum %.3g)\n",
                        euler ? "Euler angles" : "quaternions", nb, batch[nb / 2], batch[0],
                        batch[(nb * 9) / 10], sink);
        }
    } catch (const std::exception &e) {
        std::fprintf(stderr, "Simbody: %s\n", e.what());
        return 1;
    }
    return 0;
}
