/* Flow angles of the aircraft from the kinematic state. */
#include <math.h>

#include "mission/msn_kin.h"
#include "msn_vec.h"

void msn_kin_flow_angles(const msn_kin *k, double *sideslip, double *angle_of_attack)
{
    double R[9], vB[3];
    msn_cardan(k->psi, k->theta, k->phi, R);
    msn_mul_t(R, k->vel, vB);
    const double V = msn_norm(vB);
    if (sideslip) *sideslip = V > 0 ? asin(msn_clamp(vB[1] / V, -1.0, 1.0)) : 0.0;
    if (angle_of_attack) *angle_of_attack = V > 0 ? atan2(vB[2], vB[0]) : 0.0;
}
