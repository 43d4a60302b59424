/* The angle constants every module shares (header only; installed with the public API).
 * SI units and radians inside; degrees only at the edges (files, messages, plots). */
#ifndef SCANSIM_UNITS_H
#define SCANSIM_UNITS_H

#define SCN_PI 3.14159265358979323846
#define SCN_DEG (SCN_PI / 180.0) /* radians per degree: 45 * SCN_DEG */
#define SCN_R2D (180.0 / SCN_PI) /* degrees per radian: angle * SCN_R2D */

#endif
