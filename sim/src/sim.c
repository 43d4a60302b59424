/* The simulation object: the event schedule (demand steps, the flight plan's events, user
 * controller samples) at exact stop times, the servo mode switches found by the engine's root
 * finding, the observers and the results writer at every output sample. The engine (engine.h)
 * integrates the continuous state between these discrete changes, so its right-hand side is
 * smooth. (The end time of each run_until call is a stop time too: many short calls cost more
 * steps than one long one.) */
#include "scansim/units.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error_internal.h"
#include "results_internal.h"
#include "mission_run.h"
#include "sim_internal.h"


static const char *const axis_name[2] = {"azimuth", "elevation"};

/* Report an event to the results and the event listener. Returns 0, SCN_ERR_IO (the results
 * could not be written) or SCN_ERR_CALLBACK (the listener said stop), with the message set. */
int sim_emit_event(scn_sim *sim, double t, const char *kind, const char *fmt, ...)
{
    if (!sim->on_event && !sim->results) return 0;
    char detail[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(detail, sizeof detail, fmt, ap);
    va_end(ap);
    if (sim->results && sim_results_event(sim->results, t, kind, detail) < 0) {
        snprintf(sim->message, sizeof sim->message, "%s", sim_results_error(sim->results));
        return SCN_ERR_IO;
    }
    if (!sim->on_event) return 0;
    sim->in_callback++;
    int stop = sim->on_event(t, kind, detail, sim->event_data) < 0;
    sim->in_callback--;
    if (stop) {
        snprintf(sim->message, sizeof sim->message, "the event listener stopped the run");
        return SCN_ERR_CALLBACK;
    }
    return 0;
}

/* The next scene event or controller sample (HUGE_VAL if none; may be <= t: due now). */
static double next_time_event(const scn_sim *sim)
{
    const scn_scene *s = &sim->scene;
    double next = HUGE_VAL;
    const msn_axis_demand *ad[2] = {&s->demand.azimuth, &s->demand.elevation};
    for (int a = 0; a < 2; a++) {
        if (!sim->disc.fixed_override[a]) next = fmin(next, msn_axis_next_step(ad[a], sim->disc.step_index[a]));
        if (sim->ctrl[a].fn) next = fmin(next, sim->ctrl[a].next_t);
    }
    if (!s->aircraft.fixed && !sim->mission) next = fmin(next, msn_flight_next_event(&sim->plan, &sim->disc.flight));
    return fmin(next, sim_mission_next_timer(sim));
}

/* Report the flight plan's event kind (msn_flight_apply_event) at t. */
static int report_flight_event(scn_sim *sim, int kind, double t)
{
    const msn_flight_plan *p = &sim->plan;
    const scene_flight *f = &sim->scene.aircraft.flight;
    if (kind == 2)
        return sim_emit_event(sim, t, "turn", "roll out: bank back to 0, peak roll rate %.0f deg/s",
                          f->roll_rate_max * SCN_R2D);
    if (kind == 1) {
        double n = f->load_factor, a = p->g * sqrt(n * n - 1.0);
        return sim_emit_event(sim, t, "turn", "level turn %s at %.3g g: radius %.1f m, rate %.3f deg/s once banked",
                          f->direction ? "right" : "left", n, a > 0 ? p->speed * p->speed / a : 0.0,
                          p->speed > 0 ? a / p->speed * SCN_R2D : 0.0);
    }
    return sim_emit_event(sim, t, "bank", "bank demand reached %.2f deg",
                      sim->disc.flight.turning == 1 ? p->turn_sign * p->bank_final * SCN_R2D : 0.0);
}

/* Apply every time event due at t. Returns 0 or < 0 (a callback stopped the run). */
static int apply_time_events(scn_sim *sim, double t)
{
    const scn_scene *s = &sim->scene;
    const double eps = 1e-12 * fmax(1.0, fabs(t));
    const msn_axis_demand *ad[2] = {&s->demand.azimuth, &s->demand.elevation};
    int rc = 0;
    for (int a = 0; a < 2 && !rc; a++) {
        int k = sim->disc.step_index[a];
        if (!sim->disc.fixed_override[a] && msn_axis_next_step(ad[a], k) <= t + eps) {
            sim->disc.step_index[a]++;
            rc = sim_emit_event(sim, t, "step", "%s demand steps to %.6g deg", axis_name[a],
                            ad[a]->steps[k].angle * SCN_R2D);
            sim->stats.time_events++;
        }
    }
    if (!rc) rc = sim_mission_timers(sim, t);
    if (!rc && !s->aircraft.fixed && !sim->mission && msn_flight_next_event(&sim->plan, &sim->disc.flight) <= t + eps) {
        int kind = msn_flight_apply_event(&sim->plan, &sim->disc.flight, t);
        if (kind) {
            rc = report_flight_event(sim, kind, t);
            sim->stats.time_events++;
        }
    }
    if (rc) return rc;
    for (int a = 0; a < 2; a++) {
        sim_controller *c = &sim->ctrl[a];
        if (!c->fn || c->next_t > t + eps) continue;
        scn_sensors sn;
        if (sim->ops->sample(sim->engine, t, &sn) != 0) return SCN_ERR_SOLVER;
        double u = c->u_held;
        sim->in_callback++;
        int stop = c->fn(&sn, &u, c->user_data) < 0;
        sim->in_callback--;
        if (stop) {
            snprintf(sim->message, sizeof sim->message, "the %s controller stopped the run", axis_name[a]);
            return SCN_ERR_CALLBACK;
        }
        if (!isfinite(u)) {
            snprintf(sim->message, sizeof sim->message,
                     "the %s controller returned a non-finite command at t = %.9g s", axis_name[a], t);
            return SCN_ERR_CALLBACK;
        }
        c->u_held = u;
        sim->disc.u_ext[a] = u;
        /* the next sample on the fixed grid, whatever rounding did to t */
        c->next_t += c->period;
        if (c->next_t <= t + eps) c->next_t = t + c->period;
        sim->stats.time_events++;
    }
    return 0;
}

/* Switch axis a to want (bumpless) and report it. Returns 0 or < 0. */
static int switch_mode(scn_sim *sim, int a, srv_mode want, double t, double rate_d)
{
    srv_mode before = sim->disc.mode[a];
    if (!sim->ops->switch_mode(sim->engine, a, want)) return 0;
    return sim_emit_event(sim, t, "mode", "%s servo %s -> %s (rate demand %.2f deg/s)", axis_name[a],
                      srv_mode_name(before), srv_mode_name(want), rate_d * SCN_R2D);
}

static double rate_demand(scn_sim *sim, int a)
{
    scn_sensors sn;
    if (sim->ops->sample(sim->engine, sim->t, &sn) != 0) return NAN;
    return a == 0 ? sn.alpha_rate_d : sn.epsilon_rate_d;
}

/* Handle the mode-switch roots found at t. The root function of position mode rises through
 * zero where velocity control must start, that of velocity mode falls through zero where
 * position control must resume; a crossing in the other direction is no switch. */
static int apply_mode_switches(scn_sim *sim, const int roots[SIM_MAX_ROOTS])
{
    for (int a = 0; a < 2; a++) {
        srv_mode m = sim->disc.mode[a], want = m;
        if (m == SRV_MODE_POSITION && roots[SIM_ROOT_MODE_AZ + a] > 0) want = SRV_MODE_VELOCITY;
        if (m == SRV_MODE_VELOCITY && roots[SIM_ROOT_MODE_AZ + a] < 0) want = SRV_MODE_POSITION;
        if (want == m) continue;
        sim->stats.root_events++;
        int rc = switch_mode(sim, a, want, sim->t, rate_demand(sim, a));
        if (rc) return rc;
    }
    return 0;
}

/* Put each axis with built-in control into the mode its switch logic wants at the present
 * state. Root finding only sees sign changes, so after any jump of the discrete state (the
 * start, a demand set through the API, a controller removed, a scene event) the mode is
 * checked here directly, before the integration goes on. */
static int sync_modes(scn_sim *sim)
{
    for (int a = 0; a < 2; a++) {
        if (sim->disc.mode[a] == SRV_MODE_EXTERNAL) continue;
        srv_mode want = sim->ops->wanted_mode(sim->engine, a);
        int rc = switch_mode(sim, a, want, sim->t, rate_demand(sim, a));
        if (rc) return rc;
    }
    return 0;
}

/* End the run exactly at the output sample tout, just delivered: the state there and a fresh
 * start from it, so that a later run_until neither loses a root nor replays samples. Returns
 * rc, or SCN_ERR_SOLVER if the engine cannot go back to tout. */
static int stop_at_sample(scn_sim *sim, double tout, double dt, int rc)
{
    if (sim->ops->rewind(sim->engine, tout) != 0) return SCN_ERR_SOLVER;
    sim->t = tout;
    sim->need_restart = 1;
    sim->output_index++;
    sim->next_output = sim->output_index * dt;
    return rc;
}

/* Deliver every output sample up to t_reached to the results and the observer. Samples
 * inside the step just taken come from the engine's dense output. */
static int emit_outputs_until(scn_sim *sim, double t_reached)
{
    const double dt = 1.0 / sim->scene.output.rate;
    const double slack = 1e-12 * fmax(1.0, fabs(t_reached));
    while (sim->next_output <= t_reached + slack) {
        double tout = sim->next_output;
        if (sim->observer || sim->results) {
            scn_sensors sn;
            if (sim->ops->sample(sim->engine, tout, &sn) != 0) return SCN_ERR_SOLVER;
            if (sim->results && sim_results_sample(sim->results, &sn) < 0) {
                snprintf(sim->message, sizeof sim->message, "%s", sim_results_error(sim->results));
                return SCN_ERR_IO;
            }
            int stop = 0;
            if (sim->observer) {
                sim->in_callback++;
                stop = sim->observer(&sn, sim->observer_data) < 0;
                sim->in_callback--;
            }
            if (stop) {
                snprintf(sim->message, sizeof sim->message, "the observer stopped the run at t = %.9g s", tout);
                return stop_at_sample(sim, tout, dt, SCN_ERR_CALLBACK);
            }
        }
        /* A smooth run may take one integrator step over millions of samples: a stop request
         * (a signal) is honoured here too, at the sample just delivered, when the step goes on
         * beyond it, not only between steps. The request is used up, as in scn_sim_run_until. */
        if (sim->stop_requested && tout < t_reached - slack) {
            sim->stop_requested = 0;
            snprintf(sim->message, sizeof sim->message, "stopped on request at t = %.9g s", tout);
            return stop_at_sample(sim, tout, dt, SCN_ERR_INTERRUPTED);
        }
        sim->output_index++;
        sim->next_output = sim->output_index * dt;
    }
    return 0;
}

static int restart(scn_sim *sim)
{
    int rc = sync_modes(sim);
    if (rc) return rc;
    sim->need_restart = 0;
    return sim->ops->restart(sim->engine, sim->t);
}

int scn_sim_run_until(scn_sim *sim, double t_end, scn_error *err)
{
    scn_error_clear(err);
    if (!sim || !isfinite(t_end) || t_end < sim->t)
        return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL,
                             "run_until: t_end must be finite and >= the current time");
    if (sim->in_callback)
        return scn_error_set(err, SCN_ERR_STATE, NULL, 0, NULL, "run_until: called from a callback of the same simulation");
    if (sim->failed)
        return scn_error_set(err, SCN_ERR_STATE, NULL, 0, NULL, "the simulation failed earlier: %s", sim->message);
    sim->message[0] = '\0';
    int rc = 0;
    if (sim->mission_pending) {
        sim->mission_pending = 0;
        rc = sim_mission_start(sim);
    }
    if (!rc) rc = emit_outputs_until(sim, sim->t); /* a sample due now (t = 0) */
    if (!rc && next_time_event(sim) <= sim->t) {
        rc = apply_time_events(sim, sim->t);
        sim->need_restart = 1;
    }
    /* times within rounding of t_end count as reached (the integrator refuses a tiny interval) */
    const double t_tiny = 1e-12 * fmax(1.0, fabs(t_end));
    while (!rc && sim->t < t_end - t_tiny) {
        if (sim->stop_requested) {
            /* scn_sim_request_stop (a signal handler): stop between two steps, where the state
             * and every file are consistent; the request is used up, a later call goes on */
            sim->stop_requested = 0;
            snprintf(sim->message, sizeof sim->message, "stopped on request at t = %.9g s", sim->t);
            rc = SCN_ERR_INTERRUPTED;
            break;
        }
        if (sim->need_restart && (rc = restart(sim))) break;
        double t_event = next_time_event(sim);
        double t_stop = fmin(t_end, t_event), t_reached = sim->t;
        int roots[SIM_MAX_ROOTS] = {0};
        int flag = sim->ops->step(sim->engine, t_stop, &t_reached, roots);
        if (flag < 0) {
            rc = flag;
            break;
        }
        rc = emit_outputs_until(sim, t_reached);
        if (rc) break; /* an observer stop or a stop request left the state at its sample time */
        sim->t = t_reached;
        if (flag == SIM_STEP_ROOT) {
            rc = apply_mode_switches(sim, roots);
            if (!rc) rc = sim_mission_roots(sim, roots + SIM_NROOTS);
            sim->need_restart = 1;
        }
        if (!rc && t_event <= t_reached + 1e-12 * fmax(1.0, t_reached)) {
            rc = apply_time_events(sim, t_reached);
            sim->need_restart = 1;
        }
    }
    sim->ops->harvest(sim->engine, &sim->stats);
    if (rc) {
        sim->failed = rc == SCN_ERR_SOLVER || rc == SCN_ERR_PLANT || rc == SCN_ERR_IO;
        return scn_error_set(err, rc, NULL, 0, NULL, "%s", sim->message);
    }
    return SCN_OK;
}

int scn_sim_advance(scn_sim *sim, double dt, scn_error *err)
{
    if (!sim || !(dt >= 0)) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "advance: dt must be >= 0");
    return scn_sim_run_until(sim, sim->t + dt, err);
}

/* ---- creation ---------------------------------------------------------------------- */
static const sim_engine_ops *engine_for(const scn_scene *s)
{
    switch ((scene_engine)s->engine) {
    case SCENE_ENGINE_SIMBODY: return &sim_engine_simbody;
    case SCENE_ENGINE_BONDGRAPH: return &sim_engine_bondgraph;
    }
    return NULL;
}

/* The discrete state and the flight plan of the scene at t = 0. */
static void initial_discrete(scn_sim *sim)
{
    const scn_scene *s = &sim->scene;
    const scene_aircraft_initial *ic = &s->aircraft.initial;
    const scene_flight *f = &s->aircraft.flight;
    memset(&sim->disc, 0, sizeof sim->disc);
    memset(sim->ctrl, 0, sizeof sim->ctrl);
    msn_flight_plan_make(&sim->plan, sim->plan0, ic->position, ic->velocity, ic->psi,
                         f->type == SCENE_FLIGHT_TURN, f->turn_start, f->turn_end, f->direction,
                         f->load_factor, f->roll_rate_max, s->environment.g);
    sim->t = 0.0;
    sim->failed = 0;
    sim->output_index = 0;
    sim->next_output = 0.0;
    memset(&sim->stats, 0, sizeof sim->stats);
    sim->message[0] = '\0';
    sim->need_restart = 1; /* the first run starts by matching the servo modes to the state */
}

static void remember_initial_energy(scn_sim *sim)
{
    scn_energy e;
    sim->energy0 = 0;
    if (sim->ops->energy(sim->engine, &e) == 0) sim->energy0 = e.kinetic + e.potential + e.servo_stored;
}

scn_sim *scn_sim_create(const scn_scene *scene, scn_error *err)
{
    scn_error_clear(err);
    if (!scene) {
        scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "scene is NULL");
        return NULL;
    }
    scn_sim *sim = calloc(1, sizeof *sim);
    if (!sim) {
        scn_error_set(err, SCN_ERR_NOMEM, NULL, 0, NULL, "out of memory");
        return NULL;
    }
    sim->scene = *scene;
    initial_discrete(sim);
    sim->ops = engine_for(scene);
    if (!sim->ops) {
        scn_error_set(err, SCN_ERR_INPUT, scene->file, 0, "engine", "this build has no such engine");
        free(sim);
        return NULL;
    }
    if (sim_mission_create(sim, err) || sim->ops->create(sim, &sim->engine, err)) {
        scn_sim_destroy(sim);
        return NULL;
    }
    remember_initial_energy(sim);
    sim->mission_pending = 1; /* started at the first run, where its events can be reported */
    return sim;
}

void scn_sim_destroy(scn_sim *sim)
{
    if (!sim || sim->in_callback) return; /* refused from its own callback: still running */
    if (sim->results) sim_results_attach(sim->results, NULL);
    if (sim->ops && sim->engine) sim->ops->destroy(sim->engine);
    free(sim->mission);
    free(sim);
}

int scn_sim_reset(scn_sim *sim, scn_error *err)
{
    scn_error_clear(err);
    if (!sim) return scn_error_set(err, SCN_ERR_ARGUMENT, NULL, 0, NULL, "sim is NULL");
    if (sim->in_callback)
        return scn_error_set(err, SCN_ERR_STATE, NULL, 0, NULL, "reset: called from a callback of the same simulation");
    initial_discrete(sim);
    int rc = sim->ops->reset(sim->engine, err);
    if (rc) {
        sim->failed = 1;
        return rc;
    }
    remember_initial_energy(sim);
    sim->mission_pending = 1;
    return SCN_OK;
}

/* ---- queries and settings ---------------------------------------------------------- */
double scn_sim_time(const scn_sim *sim) { return sim ? sim->t : 0.0; }

double scn_sim_output_interval(const scn_sim *sim) { return sim ? 1.0 / sim->scene.output.rate : 0.0; }

const char *scn_sim_engine(const scn_sim *sim) { return sim ? sim->ops->name : ""; }

const char *scn_sim_last_refusal(const scn_sim *sim) { return sim ? sim->refusal : ""; }

int scn_sim_sensors(scn_sim *sim, scn_sensors *out)
{
    if (!sim || !out) return SCN_ERR_ARGUMENT;
    return sim->ops->sample(sim->engine, sim->t, out) ? SCN_ERR_STATE : SCN_OK;
}

int scn_sim_energy(scn_sim *sim, scn_energy *out)
{
    if (!sim || !out) return SCN_ERR_ARGUMENT;
    return sim->ops->energy(sim->engine, out);
}

int scn_sim_stats(const scn_sim *sim, scn_stats *out)
{
    if (!sim || !out) return SCN_ERR_ARGUMENT;
    *out = sim->stats;
    return SCN_OK;
}

int scn_sim_state_size(const scn_sim *sim) { return sim ? sim->ops->state_size(sim->engine) : 0; }

/* Refuse a call that takes no error record: why, for scn_sim_last_refusal. */
static int refuse(scn_sim *sim, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static int refuse(scn_sim *sim, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(sim->refusal, sizeof sim->refusal, fmt, ap);
    va_end(ap);
    return SCN_ERR_ARGUMENT;
}

int scn_sim_get_state(const scn_sim *sim, double *y, int n)
{
    if (!sim || !y || n < scn_sim_state_size(sim)) return SCN_ERR_ARGUMENT;
    sim->ops->get_state(sim->engine, y);
    return SCN_OK;
}

int scn_sim_set_state(scn_sim *sim, const double *y, int n)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->refusal[0] = '\0';
    if (!y) return refuse(sim, "scn_sim_set_state: y is NULL");
    if (n != scn_sim_state_size(sim))
        return refuse(sim, "scn_sim_set_state: n = %d is not the state size, %d", n, scn_sim_state_size(sim));
    if (sim->in_callback) return SCN_ERR_STATE;
    for (int i = 0; i < n; i++)
        if (!isfinite(y[i])) return refuse(sim, "scn_sim_set_state: y[%d] is not finite", i);
    int rc = sim->ops->set_state(sim->engine, y);
    if (rc == 0) sim->need_restart = 1; /* the modes follow the new state (sync_modes) */
    return rc;
}

int scn_sim_set_demand(scn_sim *sim, scn_axis axis, double angle)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->refusal[0] = '\0';
    if (axis != SCN_AXIS_AZIMUTH && axis != SCN_AXIS_ELEVATION)
        return refuse(sim, "scn_sim_set_demand: axis %d is not SCN_AXIS_AZIMUTH (0) or SCN_AXIS_ELEVATION (1)", (int)axis);
    if (!isfinite(angle)) return refuse(sim, "scn_sim_set_demand: the angle is not finite");
    if (sim->in_callback) return SCN_ERR_STATE;
    sim->disc.fixed_override[axis] = 1;
    sim->disc.override_angle[axis] = angle;
    sim->need_restart = 1; /* the demand jumps: restart, and let the modes follow (sync_modes) */
    return sim_emit_event(sim, sim->t, "demand", "%s demand set to %.6g deg through the API",
                      axis_name[axis], angle * SCN_R2D);
}

int scn_sim_set_controller(scn_sim *sim, scn_axis axis, scn_controller_fn fn, double rate_hz,
                           void *user_data)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->refusal[0] = '\0';
    if (axis != SCN_AXIS_AZIMUTH && axis != SCN_AXIS_ELEVATION)
        return refuse(sim, "scn_sim_set_controller: axis %d is not SCN_AXIS_AZIMUTH (0) or SCN_AXIS_ELEVATION (1)",
                      (int)axis);
    /* every sample is an integrator stop: above SCN_CONTROLLER_RATE_MAX_HZ the run would be
     * all restarts, and the sample grid would come near the time resolution of a long run */
    if (fn && !(rate_hz > 0 && rate_hz <= SCN_CONTROLLER_RATE_MAX_HZ))
        return refuse(sim, "scn_sim_set_controller: rate_hz %g is out of range: it must be in (0, %g] Hz", rate_hz,
                      SCN_CONTROLLER_RATE_MAX_HZ);
    if (sim->in_callback) return SCN_ERR_STATE;
    sim_controller *c = &sim->ctrl[axis];
    if (fn) {
        c->fn = fn;
        c->user_data = user_data;
        c->period = 1.0 / rate_hz;
        c->next_t = sim->t; /* first sample now */
        c->u_held = 0.0;
        sim->disc.u_ext[axis] = 0.0;
        sim->disc.mode[axis] = SRV_MODE_EXTERNAL;
        sim->ops->set_external(sim->engine, axis, 1);
    } else if (c->fn) {
        /* back to the built-in control without a jump in u (bumpless, srv_axis_switch) */
        sim->ops->switch_mode(sim->engine, axis, SRV_MODE_POSITION);
        sim->ops->set_external(sim->engine, axis, 0);
        memset(c, 0, sizeof *c);
    }
    sim->need_restart = 1;
    return sim_emit_event(sim, sim->t, "controller",
                      fn ? "%s: user controller installed at %.6g Hz" : "%s: built-in control restored",
                      axis_name[axis], rate_hz);
}

int scn_sim_set_observer(scn_sim *sim, scn_observer_fn fn, void *user_data)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->observer = fn;
    sim->observer_data = user_data;
    return SCN_OK;
}

int scn_sim_set_event_listener(scn_sim *sim, scn_event_fn fn, void *user_data)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->on_event = fn;
    sim->event_data = user_data;
    return SCN_OK;
}

int scn_sim_set_results(scn_sim *sim, scn_results *res)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    if (sim->in_callback) return SCN_ERR_STATE;
    if (res && sim_results_fed_by(res) && sim_results_fed_by(res) != sim) return SCN_ERR_STATE;
    if (sim->results && sim->results != res) sim_results_attach(sim->results, NULL);
    sim->results = res;
    if (res) sim_results_attach(res, sim);
    return SCN_OK;
}

int scn_sim_request_stop(scn_sim *sim)
{
    if (!sim) return SCN_ERR_ARGUMENT;
    sim->stop_requested = 1; /* the only thing done here: safe in a signal handler */
    return SCN_OK;
}
