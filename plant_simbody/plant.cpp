// The Simbody model of the scanner plant and its C interface (plant.h).
//
// Tree: Ground -Free-> aircraft B -Pin(Z_S at r_S)-> gimbal G -Pin(Y_G)-> antenna A.
// The Free mobilizer runs in Euler-angle mode: Simbody's q_rot is a body-fixed X-Y-Z sequence
// and its u are w_FM and v_FM expressed in F. Both mobilizer frames are turned by the fixed
// rotation P (columns z, -y, x; P = P^T = P^-1), so
//   R_NB = P Rx(q0) Ry(q1) Rz(q2) P = Rz(q0) Ry(-q1) Rx(q2)  =>  q_rot = (psi, -theta, phi),
//   q_trans = P x_N, u_rot = P omega_N, u_trans = P v_N.
// The shim converts the physical y of plant.h to Simbody's q, u in place (no State copy)
// and back; docs/plant.md has the derivation.
//
// Two ways to the accelerations (docs/plant.md, "Cost"):
//  - the default: no force subsystem and no System::realize per call: Simbody's lazy position
//    and velocity kinematics, its inverse-dynamics operator for the inertial and applied
//    forces (gravity and the loads as body and mobility forces in preallocated vectors) and its
//    M^-1 operator give udot (calc_udot). With fixed_aircraft the tree has no Free mobilizer
//    at all: Simbody's Ground is then the aircraft frame B (the aircraft is Ground, the
//    gimbal's pin on it), gravity is applied in B as R_NB^T g, and plant_query maps the poses
//    and momenta back to N: Simbody works on 2 dof, not 8;
//  - the reference (plant_create_reference): Force::UniformGravity and a Force::Custom in a
//    force subsystem, realize(Stage::Acceleration), and with fixed_aircraft the Free
//    mobilizer locked. tests/plant/plant_fast_path.c checks that both agree.
#include "plant_simbody/plant.h"

#include <Simbody.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>

using namespace SimTK;

namespace
{

// R_NB = Rz(psi) Ry(theta) Rx(phi), row-major.
void cardan_matrix(double psi, double th, double ph, double R[9])
{
    const double cs = std::cos(psi), ss = std::sin(psi);
    const double ct = std::cos(th), st = std::sin(th);
    const double cp = std::cos(ph), sp = std::sin(ph);
    R[0] = cs * ct;
    R[1] = cs * st * sp - ss * cp;
    R[2] = cs * st * cp + ss * sp;
    R[3] = ss * ct;
    R[4] = ss * st * sp + cs * cp;
    R[5] = ss * st * cp - cs * sp;
    R[6] = -st;
    R[7] = ct * sp;
    R[8] = ct * cp;
}

// The permutation rotation P of the Free mobilizer frames: P (a, b, c) = (c, -b, a).
inline Vec3 perm(double a, double b, double c)
{
    return Vec3(c, -b, a);
}

// Cardan rates from body rates (docs/model.md section 1): out = (psi', theta', phi').
void cardan_rates(double th, double ph, const double w[3], double out[3])
{
    const double cp = std::cos(ph), sp = std::sin(ph), ct = std::cos(th), tt = std::tan(th);
    const double s = w[1] * sp + w[2] * cp;
    out[0] = s / ct;
    out[1] = w[1] * cp - w[2] * sp;
    out[2] = w[0] + s * tt;
}

// value near ref that equals x modulo 2 pi (continuous angles across the atan2 cut).
double unwrap_near(double x, double ref)
{
    return ref + std::remainder(x - ref, 2.0 * Pi);
}

Inertia inertia_about_origin(const plant_body &b)
{
    Inertia c(b.Ixx, b.Iyy, b.Izz, b.Ixy, b.Ixz, b.Iyz);
    return c.shiftFromMassCenter(Vec3(b.cg[0], b.cg[1], b.cg[2]), b.mass);
}

Body::Rigid make_body(const plant_body &b)
{
    return Body::Rigid(
        MassProperties(b.mass, Vec3(b.cg[0], b.cg[1], b.cg[2]), inertia_about_origin(b)));
}

Rotation perm_rotation()
{
    Mat33 P(0, 0, 1, 0, -1, 0, 1, 0, 0);
    return Rotation(P, true); // exactly orthogonal, det +1
}

} // namespace

struct plant;

namespace
{
// Aircraft loads and servo torques, read from the plant's current inputs (reference path).
class Loads : public Force::Custom::Implementation
{
  public:
    Loads(const plant *pl) : pl_(pl) {}
    void calcForce(const State &s, Vector_<SpatialVec> &bodyForces, Vector_<Vec3> &,
                   Vector &mobilityForces) const override;
    Real calcPotentialEnergy(const State &) const override { return 0; }

  private:
    const plant *pl_;
};

// The aircraft: Free (Euler angles, frames turned by P) in flight and in the reference path;
// Simbody's Ground itself (which is then B) when it is held fixed in the default path: a body
// welded to Ground moves with it and takes no part in the dynamics, and a Weld mobilizer of its
// own cost ~7 % of an evaluation in Simbody's recursions (its node in every pass). What the
// aircraft's mass still enters, the system mass centre, query_out adds (its CG is B's origin).
MobilizedBody make_aircraft(SimbodyMatterSubsystem &matter, const plant_params &p, bool welded)
{
    if (welded) return matter.updGround();
    return MobilizedBody::Free(matter.Ground(), Transform(perm_rotation()), make_body(p.aircraft),
                               Transform(perm_rotation()));
}
} // namespace

struct plant {
    plant_params par;
    plant_inputs in; // inputs of the evaluation in progress (read by Loads)
    bool reference;  // the force subsystem and realize(Acceleration) path
    bool welded;     // fixed aircraft in the default path: Simbody's Ground is B
    MultibodySystem system;
    SimbodyMatterSubsystem matter;
    MobilizedBody air;
    MobilizedBody::Pin gim;
    MobilizedBody::Pin ant;
    State s;
    int qa, ua, qg, ug, qe, ue; // first q/u index of aircraft, gimbal, antenna
    double mass_total;
    // the default path's applied forces and results, sized once (no allocation per call)
    Vector mobility_forces;
    Vector_<SpatialVec> body_forces;
    Vector udot;
    Vector zero_udot; // the known udot of the inverse dynamics: all zero
    Vector residual;  // f_inertial - f_applied at udot = 0, negated in place
    Vector unit;      // e_k, and the welded tree's mass matrix columns M e_k
    Vector M_col[2];
    Vec3 g_S;       // gravity in Simbody's Ground of the evaluation in progress
    Rotation R_NS;  // Simbody's Ground in N (identity unless welded) ...
    Vec3 p_NS;      // ... and its origin in N
    char err[512];

    plant(const plant_params &p, bool ref)
        : par(p), in(), reference(ref), welded(p.fixed_aircraft && !ref), matter(system),
          air(make_aircraft(matter, p, welded)),
          gim(air, Transform(Vec3(p.r_S[0], p.r_S[1], p.r_S[2])), make_body(p.gimbal), Transform()),
          ant(gim, Transform(Rotation(-Pi / 2, XAxis)), make_body(p.antenna),
              Transform(Rotation(-Pi / 2, XAxis))),
          qa(0), ua(0), qg(0), ug(0), qe(0), ue(0),
          mass_total(p.aircraft.mass + p.gimbal.mass + p.antenna.mass), g_S(0, 0, p.g),
          R_NS(), p_NS(0)
    {
        err[0] = '\0';
        if (reference) {
            GeneralForceSubsystem forces(system); // owned by the system
            Force::UniformGravity(forces, matter, Vec3(0, 0, p.g));
            Force::Custom(forces, new Loads(this));
        }
        s = system.realizeTopology();
        matter.setUseEulerAngles(s, true);
        system.realizeModel(s);
        if (!welded && (air.getNumQ(s) != 6 || air.getNumU(s) != 6))
            throw std::runtime_error("Free mobilizer is not in Euler-angle mode");
        qa = welded ? -1 : air.getFirstQIndex(s);
        ua = welded ? -1 : air.getFirstUIndex(s);
        qg = gim.getFirstQIndex(s);
        ug = gim.getFirstUIndex(s);
        qe = ant.getFirstQIndex(s);
        ue = ant.getFirstUIndex(s);
        if (p.fixed_aircraft && !welded)
            air.lockAt(s, Vector(6, 0.0), Motion::Acceleration); // udot = 0; u set to 0
        system.realize(s, Stage::Instance);
        mobility_forces.resize(s.getNU());
        body_forces.resize(matter.getNumBodies());
        udot.resize(s.getNU());
        zero_udot.resize(s.getNU());
        zero_udot = 0.0;
        residual.resize(s.getNU());
        unit.resize(s.getNU());
        for (Vector &col : M_col)
            col.resize(s.getNU());
    }
};

namespace
{
void Loads::calcForce(const State &s, Vector_<SpatialVec> &bodyForces, Vector_<Vec3> &,
                      Vector &mobilityForces) const
{
    const plant_inputs &in = pl_->in;
    // Servo torques act on the joint coordinate: equal and opposite between the two bodies.
    pl_->gim.applyOneMobilityForce(s, 0, in.tau_az, mobilityForces);
    pl_->ant.applyOneMobilityForce(s, 0, in.tau_el, mobilityForces);
    if (pl_->par.fixed_aircraft) return;
    const Rotation &R = pl_->air.getBodyRotation(s);
    const Vec3 &v = pl_->air.getBodyOriginVelocity(s);
    Vec3 f = Vec3(in.F_c[0] + in.d[0], in.F_c[1] + in.d[1], in.F_c[2] + in.d[2]) - pl_->par.c_d * v;
    Vec3 tq = R * Vec3(in.tau_c[0], in.tau_c[1], in.tau_c[2]);
    pl_->air.applyBodyForce(s, SpatialVec(tq, f), bodyForces); // at the body origin = CG
}

int set_error(plant *pl, int code, const char *fmt, const char *what)
{
    std::snprintf(pl->err, sizeof pl->err, fmt, what);
    return code;
}

// Check y and write it into the State as Simbody's q and u. Returns 0 or a status.
int load_state(plant *pl, const double *y, double R[9])
{
    for (int i = 0; i < PLANT_NY; i++)
        if (!std::isfinite(y[i])) {
            std::snprintf(pl->err, sizeof pl->err, "plant: y[%d] is not finite", i);
            return PLANT_RECOVERABLE;
        }
    const double th = y[PLANT_Y_THETA];
    if (std::fabs(th) > PLANT_THETA_MAX) {
        std::snprintf(pl->err, sizeof pl->err,
                      "plant: aircraft elevation theta = %.3f deg beyond +-89 deg: Cardan "
                      "angles are singular at +-90 deg (docs/model.md section 7)",
                      th * 180.0 / Pi);
        return PLANT_ERR_PLANT;
    }
    cardan_matrix(y[PLANT_Y_PSI], th, y[PLANT_Y_PHI], R);
    Vector &q = pl->s.updQ();
    Vector &u = pl->s.updU();
    q[pl->qg] = y[PLANT_Y_ALPHA];
    q[pl->qe] = y[PLANT_Y_EPSILON];
    if (pl->welded) {
        // Simbody's Ground is B, held at the pose of y: gravity R_NB^T g in it
        const Mat33 RNB(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]);
        pl->R_NS = Rotation(RNB, true);
        pl->p_NS = Vec3(y[PLANT_Y_X], y[PLANT_Y_Y], y[PLANT_Y_Z]);
        pl->g_S = Vec3(R[6], R[7], R[8]) * pl->par.g; // row z of R_NB times g
        u[pl->ug] = y[PLANT_Y_ALPHA_DOT];
        u[pl->ue] = y[PLANT_Y_EPSILON_DOT];
        return 0;
    }
    const int qa = pl->qa, ua = pl->ua;
    q[qa + 0] = y[PLANT_Y_PSI];
    q[qa + 1] = -th;
    q[qa + 2] = y[PLANT_Y_PHI];
    q[qa + 3] = y[PLANT_Y_Z];
    q[qa + 4] = -y[PLANT_Y_Y];
    q[qa + 5] = y[PLANT_Y_X];
    if (pl->par.fixed_aircraft) {
        for (int i = 0; i < 6; i++)
            u[ua + i] = 0.0;
    } else {
        const double *w = y + PLANT_Y_P;
        double wn[3];
        for (int i = 0; i < 3; i++)
            wn[i] = R[3 * i] * w[0] + R[3 * i + 1] * w[1] + R[3 * i + 2] * w[2];
        u[ua + 0] = wn[2];
        u[ua + 1] = -wn[1];
        u[ua + 2] = wn[0];
        u[ua + 3] = y[PLANT_Y_VZ];
        u[ua + 4] = -y[PLANT_Y_VY];
        u[ua + 5] = y[PLANT_Y_VX];
    }
    u[pl->ug] = y[PLANT_Y_ALPHA_DOT];
    u[pl->ue] = y[PLANT_Y_EPSILON_DOT];
    return 0;
}

void pose_out(const Transform &X, plant_pose *o)
{
    for (int i = 0; i < 3; i++) {
        o->p[i] = X.p()[i];
        for (int j = 0; j < 3; j++)
            o->R[3 * i + j] = X.R()[i][j];
    }
}

// Check y, write it and the inputs (NULL: none) into the State and realize to stage.
// Returns 0 or a status with the message in pl->err. May throw (Simbody).
// The State's time is left alone: no load depends on t (inputs come explicitly), and
// setting it would invalidate Stage::Time and re-run every subsystem's realizeTime
// (~7 % of a call, measured with callgrind).
int enter(plant *pl, const double *y, const plant_inputs *in, Stage stage, double R[9])
{
    int rc = load_state(pl, y, R);
    if (rc != 0) return rc;
    if (in)
        pl->in = *in;
    else
        std::memset(&pl->in, 0, sizeof pl->in);
    pl->system.realize(pl->s, stage);
    return 0;
}

// Run body() with every exception turned into PLANT_ERR_PLANT and a message naming fn.
template <class F> int guarded(plant *pl, const char *fn, F &&body)
{
    try {
        return body();
    } catch (const std::exception &e) {
        std::snprintf(pl->err, sizeof pl->err, "%s: Simbody: %s", fn, e.what());
    } catch (...) {
        std::snprintf(pl->err, sizeof pl->err, "%s: unknown exception", fn);
    }
    return PLANT_ERR_PLANT;
}

// The default path's accelerations into pl->udot, from q and u as written by load_state: the
// gravity on the three bodies' CGs (g_S: in Simbody's Ground) and the loads as body and
// mobility forces, as the reference path's force elements apply them. No System::realize:
// Simbody's lazy position and velocity kinematics (its tree caches, what realize(Position)
// and realize(Velocity) compute first) are all the two operators below read:
//   r = calcResidualForceIgnoringConstraints(udot = 0) = f_inertial(q, u) - f_applied,
//   udot = M^-1 (-r)  (multiplyByMInv, Simbody's articulated-body inertias),
// the equations of motion M udot + f_inertial = f_applied solved by Simbody's own recursions
// (an inverse-dynamics pass, then the O(n) M^-1 operator). Simbody documents the residual
// operator as needing Stage::Velocity; what it reads are the tree position and velocity caches,
// and a cache entry read out of date throws (StateImpl::getCacheEntry), never returns stale
// values, so a Simbody that needed more would fail loudly (tests/plant/plant_fast_path.c).
// Skipped that way per call: the three subsystems' realizePosition, realizeVelocity and
// realizeDynamics (the force caches, the mobilized bodies' stage hooks), and their state
// digests (docs/plant.md, "Cost"). Only Simbody's operators allocate (their temporaries).
void calc_udot(plant *pl)
{
    const State &s = pl->s;
    const plant_inputs &in = pl->in;
    pl->matter.realizePositionKinematics(s);
    pl->matter.realizeVelocityKinematics(s);
    pl->mobility_forces = 0.0;
    pl->body_forces = SpatialVec(Vec3(0), Vec3(0));
    pl->mobility_forces[pl->ug] = in.tau_az; // the pins' mobility forces: torque and reaction
    pl->mobility_forces[pl->ue] = in.tau_el;
    const MobilizedBody *bodies[2] = {&pl->gim, &pl->ant};
    const plant_body *mass[2] = {&pl->par.gimbal, &pl->par.antenna};
    for (int b = 0; b < 2; b++) {
        const Vec3 cg(mass[b]->cg[0], mass[b]->cg[1], mass[b]->cg[2]);
        pl->matter.addInStationForce(s, bodies[b]->getMobilizedBodyIndex(), cg,
                                     mass[b]->mass * pl->g_S, pl->body_forces);
    }
    if (!pl->par.fixed_aircraft) {
        // at the aircraft CG (its body origin): weight, F_c + d - c_d v, and R_NB tau_c
        const Rotation &R = pl->air.getBodyRotation(s);
        const Vec3 &v = pl->air.getBodyOriginVelocity(s);
        Vec3 f = Vec3(in.F_c[0] + in.d[0], in.F_c[1] + in.d[1], in.F_c[2] + in.d[2]) -
                 pl->par.c_d * v + pl->par.aircraft.mass * pl->g_S;
        Vec3 tq = R * Vec3(in.tau_c[0], in.tau_c[1], in.tau_c[2]);
        pl->body_forces[pl->air.getMobilizedBodyIndex()] += SpatialVec(tq, f);
    }
    pl->matter.calcResidualForceIgnoringConstraints(s, pl->mobility_forces, pl->body_forces,
                                                    pl->zero_udot, pl->residual);
    pl->residual *= -1.0;
    if (pl->welded) {
        // 2 dof: M's columns M e_k from Simbody's O(n) M operator (no articulated-body
        // inertias; calcM does the same with a new Vector per column) and the 2 x 2 solved
        const int j[2] = {pl->ug, pl->ue};
        for (int k = 0; k < 2; k++) {
            pl->unit = 0.0;
            pl->unit[j[k]] = 1.0;
            pl->matter.multiplyByM(s, pl->unit, pl->M_col[k]);
        }
        const double a = pl->M_col[0][j[0]], b = pl->M_col[1][j[0]];
        const double c = pl->M_col[0][j[1]], d = pl->M_col[1][j[1]];
        const double det = a * d - b * c, f0 = pl->residual[j[0]], f1 = pl->residual[j[1]];
        pl->udot[j[0]] = (d * f0 - b * f1) / det;
        pl->udot[j[1]] = (a * f1 - c * f0) / det;
        return;
    }
    pl->matter.multiplyByMInv(s, pl->residual, pl->udot);
}

// ydot from the accelerations ud (Simbody's udot) and y.
int deriv_out(plant *pl, const double *y, const double R[9], const Vector &ud, double *ydot)
{
    const int ua = pl->ua;
    ydot[PLANT_Y_ALPHA] = y[PLANT_Y_ALPHA_DOT];
    ydot[PLANT_Y_EPSILON] = y[PLANT_Y_EPSILON_DOT];
    ydot[PLANT_Y_ALPHA_DOT] = ud[pl->ug];
    ydot[PLANT_Y_EPSILON_DOT] = ud[pl->ue];
    if (pl->par.fixed_aircraft) {
        for (int i = 0; i < 6; i++) {
            ydot[PLANT_Y_X + i] = 0.0;
            ydot[PLANT_Y_VX + i] = 0.0;
        }
        return 0;
    }
    double rates[3];
    cardan_rates(y[PLANT_Y_THETA], y[PLANT_Y_PHI], y + PLANT_Y_P, rates);
    ydot[PLANT_Y_PSI] = rates[0];
    ydot[PLANT_Y_THETA] = rates[1];
    ydot[PLANT_Y_PHI] = rates[2];
    for (int i = 0; i < 3; i++)
        ydot[PLANT_Y_X + i] = y[PLANT_Y_VX + i];
    // v_N' = P udot_trans; omega_N' = P udot_rot; omega_B' = R_NB^T omega_N'.
    Vec3 aN = perm(ud[ua + 3], ud[ua + 4], ud[ua + 5]);
    Vec3 bN = perm(ud[ua + 0], ud[ua + 1], ud[ua + 2]);
    for (int i = 0; i < 3; i++) {
        ydot[PLANT_Y_VX + i] = aN[i];
        ydot[PLANT_Y_P + i] = R[i] * bN[0] + R[3 + i] * bN[1] + R[6 + i] * bN[2];
    }
    return 0;
}

// The outputs from the State realized to Velocity (plant_query after enter()). Simbody's
// Ground is N, or B at the pose of y when the aircraft is welded (X_NS = (R_NS, p_NS); B is at
// rest, so velocities in N are those in Simbody's Ground turned by R_NS).
int query_out(plant *pl, const double *y, plant_outputs *out)
{
    const State &s = pl->s;
    const Transform X_NS(pl->R_NS, pl->p_NS);
    const Rotation &R_NS = pl->R_NS;
    const Transform XB = X_NS * pl->air.getBodyTransform(s);
    const Transform XG = X_NS * pl->gim.getBodyTransform(s);
    const Transform XA = X_NS * pl->ant.getBodyTransform(s);
    pose_out(XB, &out->aircraft);
    pose_out(XG, &out->gimbal);
    pose_out(XA, &out->antenna);
    // Cardan angles from R_NB (Z-Y-X extraction), kept continuous with y.
    const Mat33 &R = XB.R().asMat33();
    double th = std::atan2(-R[2][0], std::sqrt(R[0][0] * R[0][0] + R[1][0] * R[1][0]));
    out->theta = th;
    out->psi = unwrap_near(std::atan2(R[1][0], R[0][0]), y[PLANT_Y_PSI]);
    out->phi = unwrap_near(std::atan2(R[2][1], R[2][2]), y[PLANT_Y_PHI]);
    const Vec3 wN_B = R_NS * pl->air.getBodyAngularVelocity(s);
    const Vec3 wN_G = R_NS * pl->gim.getBodyAngularVelocity(s);
    const Vec3 wN_A = R_NS * pl->ant.getBodyAngularVelocity(s);
    const Vec3 wB = ~XB.R() * wN_B;
    for (int i = 0; i < 3; i++)
        out->pqr[i] = wB[i];
    double rates[3];
    cardan_rates(out->theta, out->phi, out->pqr, rates);
    out->psi_dot = rates[0];
    out->theta_dot = rates[1];
    out->phi_dot = rates[2];
    // Joint angles and rates from the relative body rotations and angular velocities.
    const Rotation RSG = ~XB.R() * XG.R(); // S has the orientation of B
    const Rotation RGA = ~XG.R() * XA.R();
    out->alpha = unwrap_near(std::atan2(RSG[1][0], RSG[0][0]), y[PLANT_Y_ALPHA]);
    out->epsilon = unwrap_near(std::atan2(RGA[0][2], RGA[0][0]), y[PLANT_Y_EPSILON]);
    out->alpha_dot = dot(wN_G - wN_B, XB.R().z());
    out->epsilon_dot = dot(wN_A - wN_G, XG.R().y());
    const Vec3 v = R_NS * pl->air.getBodyOriginVelocity(s);
    Vec3 c_S = pl->matter.calcSystemMassCenterLocationInGround(s);
    Vec3 vc_S = pl->matter.calcSystemMassCenterVelocityInGround(s);
    if (pl->welded) {
        // Simbody's bodies are G and A only; the aircraft's mass sits at rest at S's origin
        const double share = (pl->par.gimbal.mass + pl->par.antenna.mass) / pl->mass_total;
        c_S *= share;
        vc_S *= share;
    }
    const Vec3 c = X_NS * c_S;
    const Vec3 vc = R_NS * vc_S;
    for (int i = 0; i < 3; i++) {
        out->v_cg[i] = v[i];
        out->sys_cg[i] = c[i];
        out->sys_v_cg[i] = vc[i];
    }
    out->kinetic = pl->matter.calcKineticEnergy(s);
    out->potential = -pl->mass_total * pl->par.g * c[2];
    // about Simbody's Ground origin in its frame; about N's origin: H_N = R H + p_NS x P_N
    const SpatialVec h = pl->matter.calcSystemMomentumAboutGroundOrigin(s);
    const Vec3 P = R_NS * h[1];
    const Vec3 H = R_NS * h[0] + pl->p_NS % P;
    for (int i = 0; i < 3; i++) {
        out->H[i] = H[i];
        out->P[i] = P[i];
    }
    return 0;
}

} // namespace

extern "C" {

namespace
{
plant *create(const plant_params *p, bool reference, char *err, size_t errlen)
{
    if (plant_params_check(p, err, errlen) != 0) return nullptr;
    try {
        return new plant(*p, reference);
    } catch (const std::exception &e) {
        if (err && errlen)
            std::snprintf(err, errlen, "plant: Simbody model construction failed: %s", e.what());
    } catch (...) {
        if (err && errlen) std::snprintf(err, errlen, "plant: Simbody model construction failed");
    }
    return nullptr;
}
} // namespace

plant *plant_create(const plant_params *p, char *err, size_t errlen)
{
    plant *pl = create(p, false, err, errlen);
    if (!pl) return nullptr;
    // The default path calls Simbody's residual-force and mass-matrix operators on lazily
    // realized kinematics, below the stages their documentation names (above). Simbody 3.7
    // checks every cache it reads there and throws rather than return a stale value; a Simbody
    // that needed more would throw at every call. One trial evaluation here finds that, and the
    // plant is then built on the reference path (System::realize) instead.
    double y[PLANT_NY] = {0}, ydot[PLANT_NY];
    y[PLANT_Y_EPSILON] = 0.1;
    y[PLANT_Y_ALPHA_DOT] = 0.2;
    plant_inputs in = {};
    if (plant_deriv(pl, 0.0, y, &in, ydot) == 0) return pl;
    plant_destroy(pl);
    return create(p, true, err, errlen);
}

plant *plant_create_reference(const plant_params *p, char *err, size_t errlen)
{
    return create(p, true, err, errlen);
}

void plant_destroy(plant *pl)
{
    try {
        delete pl;
    } catch (...) {
    }
}

const plant_params *plant_get_params(const plant *pl)
{
    return pl ? &pl->par : nullptr;
}

int plant_state_size(void)
{
    return PLANT_NY;
}

const char *plant_last_error(const plant *pl)
{
    return pl ? pl->err : "plant: NULL handle";
}

int plant_set_initial(const plant *pl, const plant_initial *ic, double *y, char *err, size_t errlen)
{
    if (!pl || !ic || !y) {
        if (err && errlen) std::snprintf(err, errlen, "plant_set_initial: NULL argument");
        return PLANT_ERR_ARGUMENT;
    }
    if (!(std::fabs(ic->theta) <= PLANT_THETA_MAX)) {
        if (err && errlen)
            std::snprintf(err, errlen, "plant_set_initial: theta = %g deg: must be within +-89 deg",
                          ic->theta * 180.0 / Pi);
        return PLANT_ERR_ARGUMENT;
    }
    const int fixed = pl->par.fixed_aircraft;
    for (int i = 0; i < 3; i++) {
        y[PLANT_Y_X + i] = ic->pos[i];
        y[PLANT_Y_VX + i] = fixed ? 0.0 : ic->vel[i];
        y[PLANT_Y_P + i] = fixed ? 0.0 : ic->pqr[i];
    }
    y[PLANT_Y_PSI] = ic->psi;
    y[PLANT_Y_THETA] = ic->theta;
    y[PLANT_Y_PHI] = ic->phi;
    y[PLANT_Y_ALPHA] = ic->alpha;
    y[PLANT_Y_EPSILON] = ic->epsilon;
    y[PLANT_Y_ALPHA_DOT] = ic->alpha_dot;
    y[PLANT_Y_EPSILON_DOT] = ic->epsilon_dot;
    if (err && errlen) err[0] = '\0';
    return 0;
}

int plant_deriv(plant *pl, double t, const double *y, const plant_inputs *in, double *ydot)
{
    if (!pl) return PLANT_ERR_ARGUMENT;
    if (!y || !ydot)
        return set_error(pl, PLANT_ERR_ARGUMENT, "plant_deriv: NULL %s", !y ? "y" : "ydot");
    (void)t; // autonomous model: every load comes in through in
    return guarded(pl, "plant_deriv", [&]() {
        double R[9];
        if (pl->reference) {
            int rc = enter(pl, y, in, Stage::Acceleration, R);
            return rc != 0 ? rc : deriv_out(pl, y, R, pl->s.getUDot(), ydot);
        }
        // Stage::Instance: realized at construction, so no realize here (calc_udot)
        int rc = enter(pl, y, in, Stage::Instance, R);
        if (rc != 0) return rc;
        calc_udot(pl);
        return deriv_out(pl, y, R, pl->udot, ydot);
    });
}

int plant_query(plant *pl, double t, const double *y, plant_outputs *out)
{
    if (!pl) return PLANT_ERR_ARGUMENT;
    if (!y || !out)
        return set_error(pl, PLANT_ERR_ARGUMENT, "plant_query: NULL %s", !y ? "y" : "out");
    (void)t;
    return guarded(pl, "plant_query", [&]() {
        double R[9];
        int rc = enter(pl, y, nullptr, Stage::Velocity, R);
        return rc != 0 ? rc : query_out(pl, y, out);
    });
}

int plant_static_joint_torques(plant *pl, const double *y, double tau[2])
{
    if (!pl) return PLANT_ERR_ARGUMENT;
    if (!y || !tau)
        return set_error(pl, PLANT_ERR_ARGUMENT, "plant_static_joint_torques: NULL %s",
                         !y ? "y" : "tau");
    return guarded(pl, "plant_static_joint_torques", [&]() {
        double R[9];
        int rc = enter(pl, y, nullptr, Stage::Position, R);
        if (rc != 0) return rc;
        const State &s = pl->s;
        const Vec3 pS = pl->gim.getBodyOriginLocation(s);
        const Vec3 zS = pl->air.getBodyRotation(s).z(), yG = pl->gim.getBodyRotation(s).y();
        const Vec3 FG = pl->par.gimbal.mass * pl->g_S; // gravity in Simbody's Ground
        const Vec3 FA = pl->par.antenna.mass * pl->g_S;
        const Vec3 MA = (pl->ant.findMassCenterLocationInGround(s) - pS) % FA;
        const Vec3 MG = (pl->gim.findMassCenterLocationInGround(s) - pS) % FG;
        tau[0] = -dot(MG + MA, zS);
        tau[1] = -dot(MA, yG);
        return 0;
    });
}

int plant_load_response(plant *pl, const double *y, double dydot[PLANT_NLOAD][PLANT_NY])
{
    if (!pl) return PLANT_ERR_ARGUMENT;
    if (!y || !dydot)
        return set_error(pl, PLANT_ERR_ARGUMENT, "plant_load_response: NULL %s", !y ? "y" : "dydot");
    return guarded(pl, "plant_load_response", [&]() {
        double R[9];
        int rc = enter(pl, y, nullptr, Stage::Position, R);
        if (rc != 0) return rc;
        std::memset(dydot, 0, PLANT_NLOAD * sizeof dydot[0]);
        Matrix M;
        pl->matter.calcM(pl->s, M);
        const int joint[2] = {pl->ug, pl->ue};
        if (pl->par.fixed_aircraft) {
            // the aircraft's mobilities are locked: only the joints' 2 x 2 block moves
            const double a = M(joint[0], joint[0]), b = M(joint[0], joint[1]);
            const double c = M(joint[1], joint[0]), d = M(joint[1], joint[1]);
            const double det = a * d - b * c;
            dydot[PLANT_LOAD_TAU_AZ][PLANT_Y_ALPHA_DOT] = d / det;
            dydot[PLANT_LOAD_TAU_AZ][PLANT_Y_EPSILON_DOT] = -c / det;
            dydot[PLANT_LOAD_TAU_EL][PLANT_Y_ALPHA_DOT] = -b / det;
            dydot[PLANT_LOAD_TAU_EL][PLANT_Y_EPSILON_DOT] = a / det;
            return 0;
        }
        FactorLU lu(M);
        const int ua = pl->ua;
        for (int k = 0; k < PLANT_NLOAD; k++) {
            // the generalised force of the unit load: a joint torque on its mobility; a force
            // f_N or a torque tq_N on the Free mobilizer's u = (P omega_N, P v_N) is (P tq_N, P f_N)
            Vector f(M.nrow(), 0.0), ud;
            if (k < 2) {
                f[joint[k]] = 1.0;
            } else if (k < PLANT_LOAD_TAU_C) {
                const int i = k - PLANT_LOAD_F;
                const Vec3 g = perm(i == 0, i == 1, i == 2);
                for (int m = 0; m < 3; m++) f[ua + 3 + m] = g[m];
            } else {
                const int i = k - PLANT_LOAD_TAU_C; // tq_N = R e_i, column i of R_NB
                const Vec3 g = perm(R[i], R[3 + i], R[6 + i]);
                for (int m = 0; m < 3; m++) f[ua + m] = g[m];
            }
            lu.solve(f, ud);
            dydot[k][PLANT_Y_ALPHA_DOT] = ud[pl->ug];
            dydot[k][PLANT_Y_EPSILON_DOT] = ud[pl->ue];
            const Vec3 aN = perm(ud[ua + 3], ud[ua + 4], ud[ua + 5]);
            const Vec3 bN = perm(ud[ua + 0], ud[ua + 1], ud[ua + 2]);
            for (int i = 0; i < 3; i++) {
                dydot[k][PLANT_Y_VX + i] = aN[i];
                dydot[k][PLANT_Y_P + i] = R[i] * bN[0] + R[3 + i] * bN[1] + R[6 + i] * bN[2];
            }
        }
        return 0;
    });
}

} // extern "C"
