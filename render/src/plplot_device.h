/* Whether PLplot can find the cairo driver the figures draw with (its extcairo device).
 * Private to render/. PLplot ends the process (plexit calls exit) when it finds no drivers or
 * not the device asked for, with its driver package missing or PLPLOT_DRV_DIR pointing
 * elsewhere; even listing its devices (plgDevs) does. The library never calls exit, and a
 * preloading thread warms PLplot up while a simulation runs, so every plinit is preceded by
 * this check, which asks the file system where PLplot would look, not PLplot. */
#ifndef SCANSIM_RENDER_PLPLOT_DEVICE_H
#define SCANSIM_RENDER_PLPLOT_DEVICE_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#ifndef SCANSIM_PLPLOT_DRV_DIR /* pkg-config plplot's drvdir, set by render/CMakeLists.txt */
#define SCANSIM_PLPLOT_DRV_DIR "/usr/lib/x86_64-linux-gnu/plplot5.15.0/drivers"
#endif

/* 1 when the cairo driver's description and module are where PLplot looks: PLPLOT_DRV_DIR,
 * else the directory PLplot was built with. */
static inline int rnd_plplot_has_extcairo(void)
{
    const char *dir = getenv("PLPLOT_DRV_DIR");
    if (!dir || !dir[0]) dir = SCANSIM_PLPLOT_DRV_DIR;
    char info[1024], module[1024];
    snprintf(info, sizeof info, "%s/cairo.driver_info", dir);
    snprintf(module, sizeof module, "%s/cairo.so", dir);
    return access(info, R_OK) == 0 && access(module, R_OK) == 0;
}

#endif
