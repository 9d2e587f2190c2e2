"""deploy's trial sequence: one RunTeam goal on two bridges, from its checks to the measured
fitness (plain Python, no rclpy: tests drive whole trials, faults included, on a fake clock).

deploy.py holds the rules (TrackerView, TrialMonitor, the start poses); TrialRunner runs them
in order: check the goal and the e-stop; wait for both bridges' start and stop services and
their diagnostics (a link 'up'); predict the fitness; wait for a live tracker; place the start
poses when asked (lab/place, or a prompt in the log until the tracker sees them); give both
bridges one start time; follow the trial through the tracker poses and the gait cycles the
bridges report until it ends (max_steps, left_arena, link_lost, tracker_silent, a cancel, the
stop service, the e-stop); stand both robots on every other end; measure the box and sum up.

Ports (deploy_node.py holds the ROS ones, the tests fakes):
- bridges: ready(robot, service) and service_name(robot, service), service 'start' or 'stop';
  start({robot: (chromosome, start_time, max_steps)}, timeout) -> {robot: answer or None},
  answers as StartRun's response (accepted, message, run, pulse_period); stop(timeout) -> the
  robots ('a', 'b') that did not answer.
- placement (lab/place): ready(), name, place({entity: (x, y, heading) in units}, timeout) ->
  an answer with success and message, or None.
- clock: now(), ROS time in s (what the tracker and the bridges stamp); wait(seconds) lets that
  much time pass; wait(until=condition, timeout=s) polls the condition until it holds (True) or
  the timeout has passed (False; None = no limit).
Inputs, from any thread: on_pose, on_gait_cycle, on_bumper, on_link_state, on_estop,
request_stop; status() is deploy's diagnostics.
"""
import collections
import math
import threading
import time

from servobot_sim import arena_config, team_trial
from servobot_sim.units import to_metres, to_units

from . import deploy

ROBOTS = deploy.ROBOTS
SERVICES = ('start', 'stop')   # each bridge's services deploy calls
POLL = 0.02          # s between two looks at a running trial
CALL_TIMEOUT = 2.0   # s for a bridge's or the lab's service to answer
SERVICE_WAIT = 5.0   # s a goal waits for a bridge's (or the lab's) services to appear: discovery
# of nodes started at the same time takes seconds on a loaded host
DIAG_WAIT = 3.0      # s to wait for a bridge's first diagnostics (they come at 1 Hz); older
# than this, the bridge is gone (a killed process keeps its services in the graph for a while)
START_MARGIN = 0.2   # s before the shared start time by which both bridges must have answered
BUSY = 'a trial is running; one at a time (cancel it first)'
STATUS_NAME = 'deploy: team trials'   # the name of deploy's status on /diagnostics


class RealClock:
    """The node's clock: now() is `now()` (ROS time), waits pass in real (monotonic) time."""

    def __init__(self, now):
        self.now = now

    def wait(self, seconds=None, until=None, timeout=None, poll=POLL):
        if until is None:
            time.sleep(seconds)
            return True
        end = None if timeout is None else time.monotonic() + timeout
        while True:
            if until():
                return True
            if end is not None and time.monotonic() > end:
                return False
            time.sleep(poll)


class TrialRunner:
    """deploy's team trials, one at a time (its RunTeam server refuses a second goal).

    tracker_topics: {entity: the tracker topic's full name} and estop_topic, for messages.
    log: info, warning and error, as a node's logger.
    """

    def __init__(self, settings, config, table, bridges, placement, clock, log,
                 tracker_topics, estop_topic):
        self.settings, self.config, self.table = settings, config, table
        self.bridges, self.placement, self.clock, self.log = bridges, placement, clock, log
        self.tracker_topics = dict(tracker_topics)
        self.estop_topic = estop_topic
        self._lock = threading.Lock()
        self.view = deploy.TrackerView()
        self._cycles = {r: collections.deque(maxlen=2000) for r in ROBOTS}
        self._bumpers = {r: collections.deque(maxlen=20000) for r in ROBOTS}
        self._link_state = {}          # robot -> (link_state of its bridge's last diagnostics,
        #                                      when they came)
        self._wrong_frames = set()
        self._estop = False
        self._stop_request = None      # why the running trial must stop (stop service, e-stop)
        self._cancelled = None         # the running goal's cancel check; None while idle
        self._monitor = None
        self._state = 'idle'
        self.last_result = ''
        self.trials = 0

    @property
    def active(self):
        """A trial runs (from its goal's checks to its record)."""
        return self._cancelled is not None

    # --- inputs (any thread)
    def on_pose(self, entity, frame, stamp, x, y, heading=0.0):
        """A tracker pose of 'a', 'b' or 'box': frame id, capture time (ROS s), x and y in
        metres, heading in rad (a box has none). A pose in another frame than the arena's is
        dropped and logged once per entity and frame; a pose that is not finite is dropped."""
        now = self.clock.now()
        if frame != team_trial.FRAME:
            with self._lock:
                new = (entity, frame) not in self._wrong_frames
                self._wrong_frames.add((entity, frame))
            if new:
                self.log.error(f'{self.tracker_topics[entity]}: pose in frame {frame!r} '
                               f'ignored; the tracker must publish in frame {team_trial.FRAME!r}'
                               ' (metres, origin at the corner the robots start in)')
            return
        heading = heading if entity != 'box' else 0.0
        if not all(math.isfinite(v) for v in (x, y, heading)):
            return
        with self._lock:
            self.view.add(entity, stamp, now, to_units(x), to_units(y), heading)

    def on_gait_cycle(self, robot, run, step, gait, offset_pulses, skipped, last, sent):
        """A GaitCycle a bridge reported; sent: its stamp (ROS s)."""
        report = (run, step, gait, offset_pulses, skipped, last, sent, self.clock.now())
        with self._lock:
            self._cycles[robot].append(report)
            if self._monitor is not None:
                self._monitor.on_gait_cycle(robot, *report)

    def on_bumper(self, robot, closed):
        event = (self.clock.now(), bool(closed))
        with self._lock:
            self._bumpers[robot].append(event)
            if self._monitor is not None:
                self._monitor.on_bumper(robot, event[1], event[0])

    def on_link_state(self, robot, state):
        """The link_state of the robot's bridge's diagnostics."""
        with self._lock:
            self._link_state[robot] = (state, self.clock.now())

    def on_estop(self, engaged):
        """The e-stop: engaged, it stops the running trial and refuses trials until released."""
        with self._lock:
            self._estop = bool(engaged)
            if self._estop and self.active:
                self._stop_request = f'e-stop on {self.estop_topic}'
        if engaged:
            self.log.error(f'e-stop engaged ({self.estop_topic}): every robot stands; '
                           'trials refused until it is released')

    def request_stop(self, reason):
        """End the running trial 'stopped' for `reason` (both robots stand); whether one ran."""
        with self._lock:
            if self.active:
                self._stop_request = reason
            return self.active

    def stop_service(self):
        """deploy's stop service: (success, message); both robots stand, a trial stops."""
        self.request_stop('stop service')
        missing = self.stand_all()
        message = ('robot_a and robot_b stand' if not missing else
                   f'no answer to stop from {", ".join(missing)}')
        self.log.warning(f'stop service: {message}')
        return not missing, message

    def stand_all(self):
        """Call both bridges' stop at once; the robots ('robot_a', ...) that did not answer."""
        return [f'robot_{r}' for r in self.bridges.stop(CALL_TIMEOUT)]

    # --- a trial (the RunTeam server's thread)
    def run(self, goal, cancelled, feedback):
        """One RunTeam goal (read by attribute) to its team_trial.TeamTrial. cancelled(): the
        client asked to cancel; feedback(step, poses, t, contact): after each gait cycle."""
        with self._lock:
            self._cancelled, self._stop_request, self._state = cancelled, None, 'starting'
        try:
            record = self._trial(goal, feedback)
        finally:
            with self._lock:
                self._cancelled, self._monitor, self._state = None, None, 'idle'
        return self._finished(record)

    def fault(self, exc):
        """The record of a trial that raised `exc`: both robots stand, it ended 'stopped'."""
        self.log.warning('run_team: standing both robots after the internal error')
        self.stand_all()
        return self._finished(team_trial.TeamTrial(
            team_trial.END_STOPPED, f'internal error: {type(exc).__name__}: {exc}'))

    def _finished(self, record):
        with self._lock:
            self.trials += 1
            self.last_result = f'{record.end_reason}: {record.message}'
        return record

    def _interrupted(self):
        """(end_reason, message) if the client cancelled or a stop came, else None."""
        with self._lock:
            return self._interrupted_locked()

    def _interrupted_locked(self):
        if self._cancelled is not None and self._cancelled():
            return team_trial.END_CANCELLED, 'cancelled by the client'
        return (team_trial.END_STOPPED, self._stop_request) if self._stop_request else None

    def _wait(self, ready, timeout):
        """Wait until ready() ('ok'), `timeout` s pass ('timeout'; None = no limit) or the goal
        is interrupted ((end_reason, message))."""
        outcome = []

        def done():
            if ready():
                outcome.append('ok')
            else:
                interrupted = self._interrupted()
                if interrupted:
                    outcome.append(interrupted)
            return bool(outcome)
        return outcome[-1] if self.clock.wait(until=done, timeout=timeout) else 'timeout'

    def _bridges_problem(self):
        """Why the two bridges cannot run a trial now (a refusal's text, or the goal's
        (end_reason, message) if it was interrupted meanwhile), or None."""
        for robot in ROBOTS:
            for service in SERVICES:
                outcome = self._wait(lambda r=robot, s=service: self.bridges.ready(r, s),
                                     SERVICE_WAIT)
                if outcome == 'timeout':
                    return (f"robot_{robot}'s bridge is not running: no "
                            f'{self.bridges.service_name(robot, service)} service')
                if outcome != 'ok':
                    return outcome
        for robot in ROBOTS:
            drivers = self.bridges.drivers(robot)
            if len(drivers) > 1:   # both would drive the one robot from one StartRun
                return (f'{len(drivers)} bridges drive robot_{robot} on this graph (nodes '
                        f'{", ".join(drivers)}): refusing goals until one is gone')

        def states():
            with self._lock:
                return dict(self._link_state)
        self.clock.wait(until=lambda: len(states()) == len(ROBOTS), timeout=DIAG_WAIT)
        seen = states()
        now = self.clock.now()
        for robot in ROBOTS:
            state, t = seen.get(robot, (None, None))
            if state is None:
                return f"robot_{robot}'s bridge published no diagnostics within {DIAG_WAIT:g} s"
            if now - t > DIAG_WAIT:
                return (f"robot_{robot}'s bridge is silent: no diagnostics for {now - t:.1f} s "
                        '(is it running?)')
            if state != 'up':
                return (f"robot_{robot}'s serial link is {state!r} (its bridge's diagnostics): "
                        'check the Stamp, its cable and port')
        return None

    def _trial(self, goal, feedback):
        try:
            team, steps = team_trial.check_goal(goal, stages=(arena_config.STAGE_TEAM,))
        except ValueError as exc:
            return team_trial.refused(str(exc))
        with self._lock:
            estop = self._estop
        if estop:
            return team_trial.refused(f'e-stop engaged ({self.estop_topic}): publish false on '
                                      f'{self.estop_topic} to release it')
        problem = self._bridges_problem()
        if isinstance(problem, tuple):   # cancelled or stopped while it waited
            reason, message = problem
            return team_trial.TeamTrial(reason, f'{message}, before the trial started')
        if problem:
            return team_trial.refused(problem)
        predicted = (team_trial.predicted_fitness(team, steps, self.config, self.table)
                     if goal.from_start_poses else math.nan)
        outcome = self._wait(lambda: not self._silent(), self.settings.tracker_timeout + 2.0)
        if outcome != 'ok':
            return self._not_started(outcome, predicted, self._tracker_silence())
        if goal.from_start_poses:
            record = self._place(predicted)
            if record is not None:
                return record
            return self._run(goal.team, steps, predicted, feedback)
        # from where they stand: poses captured after the goal came (a placement just before
        # it must not be judged on a sample taken before), a place they can start from
        since = self.clock.now()
        outcome = self._wait(lambda: self._tracked_since(since) is not None,
                             self.settings.tracker_timeout + 2.0)
        if outcome != 'ok':
            return self._not_started(outcome, predicted, self._tracker_silence())
        here = self._tracked_since(since)
        try:
            team_trial.check_start(here, self.config)
        except ValueError as exc:
            return team_trial.refused(f'from_start_poses false: {exc}')

        def predict(start):   # from the poses tracked at the start (row 0), else from here
            return team_trial.prediction_from(team, steps, start or here, self.config,
                                              self.table)
        predicted, _ = predict(here)
        return self._run(goal.team, steps, predicted, feedback, predict)

    def _tracked_since(self, t):
        """{'a': (x, y, heading), 'b': ..., 'box': (x, y)} captured at or after `t`, or None."""
        with self._lock:
            samples = {e: self.view.first_after(e, t) for e in deploy.ENTITIES}
        if any(sample is None for sample in samples.values()):
            return None
        return {e: sample.pose if e != 'box' else sample.pose[:2]
                for e, sample in samples.items()}

    def _silent(self):
        with self._lock:
            return self.view.silent(self.clock.now(), self.settings.tracker_timeout)

    def _tracker_silence(self):
        names = ', '.join(self.tracker_topics[e] for e, _ in self._silent())
        return (f'no fresh tracker pose on {names} (tracker_timeout '
                f'{self.settings.tracker_timeout:g} s)')

    def _not_started(self, outcome, predicted, timeout_text, timeout_reason=None):
        if outcome == 'timeout':
            reason = timeout_reason or team_trial.END_TRACKER_SILENT
            return team_trial.TeamTrial(reason, timeout_text, predicted_fitness=predicted)
        reason, message = outcome
        self.stand_all()
        return team_trial.TeamTrial(reason, f'{message}, before the trial started',
                                    predicted_fitness=predicted)

    def _place(self, predicted):
        """Start poses: placed by lab/place (lab) or waited for (hardware); None when placed,
        else the record of why the trial did not start."""
        s = self.settings
        poses = deploy.start_poses(self.config)
        with self._lock:
            self._state = 'placing'
        if s.placement == 'lab':
            name = self.placement.name
            outcome = self._wait(self.placement.ready, SERVICE_WAIT)
            if outcome == 'timeout':
                return team_trial.refused(f"placement 'lab': no {name} service (is virtual_lab "
                                          'running?)', predicted)
            if outcome != 'ok':
                return self._not_started(outcome, predicted, '')
            answer = self.placement.place(poses, CALL_TIMEOUT)
            if answer is None:
                return team_trial.refused(f"placement 'lab': {name} did not answer (is "
                                          'virtual_lab running?)', predicted)
            if not answer.success:
                return team_trial.refused(f'lab/place refused the start poses: '
                                          f'{answer.message}', predicted)
            timeout = s.placement_timeout or 10.0
        else:
            timeout = s.placement_timeout or None
        state = {'since': None, 'prompted': -math.inf, 'off': []}

        def placed():
            now = self.clock.now()
            with self._lock:
                ok, off = deploy.placement_offsets(self.view, self.config, s, now)
            state['off'] = off
            if not ok:
                state['since'] = None
                if s.placement == 'wait' and now - state['prompted'] >= deploy.PROMPT_EVERY:
                    state['prompted'] = now
                    self.log.warning(deploy.placement_prompt(self.config, s, off))
                return False
            if state['since'] is None:
                state['since'] = now
            return now - state['since'] >= deploy.PLACEMENT_HOLD
        outcome = self._wait(placed, timeout)
        if outcome == 'ok':
            return None
        if outcome != 'timeout':   # cancelled or stopped (a wait without a timeout)
            return self._not_started(outcome, predicted, '')
        wrong = '; '.join(f'{deploy.NAMES[e]} {text}' for e, text in state['off'])
        return self._not_started(outcome, predicted, f'the start poses were not reached within '
                                 f'{timeout:g} s: {wrong}', team_trial.END_REJECTED)

    def _run(self, team, steps, predicted, feedback, predict=None):
        """predict(start row) -> (predicted, why NaN): the prediction from where the trial
        really started, in place of `predicted` (from_start_poses false)."""
        s = self.settings
        start = self.clock.now() + s.start_delay
        wait = max(s.start_delay - START_MARGIN, 0.1)
        answers = self.bridges.start({r: (getattr(team, f'robot_{r}'), start, steps)
                                      for r in ROBOTS}, wait)
        problem = None
        for robot, answer in answers.items():
            if answer is None:
                problem = f'robot_{robot} did not answer start within {wait:g} s'
            elif not answer.accepted:
                problem = f'robot_{robot} refused the start: {answer.message}'
        if problem is None and abs(answers['a'].pulse_period - answers['b'].pulse_period) > 1e-9:
            problem = (f"the bridges' pulse periods differ ({answers['a'].pulse_period * 1e3:g} "
                       f"and {answers['b'].pulse_period * 1e3:g} ms): give both the same baud "
                       'and stop bits')
        if problem:
            self.stand_all()
            return team_trial.refused(problem, predicted)
        monitor = deploy.TrialMonitor(s, self.config, steps, start, answers['a'].pulse_period,
                                      {r: answers[r].run for r in ROBOTS})
        with self._lock:
            for robot in ROBOTS:
                for report in self._cycles[robot]:
                    monitor.on_gait_cycle(robot, *report)
                for t, closed in self._bumpers[robot]:
                    monitor.on_bumper(robot, closed, t)
            self._monitor, self._state = monitor, 'running'
        self.log.info(f'trial: {steps} gait cycles ({steps * monitor.cycle_s:.1f} s) from '
                      f'{start:.3f}, robot_a run {answers["a"].run}, robot_b run '
                      f'{answers["b"].run}; predicted fitness {predicted:.1f}')

        def publish(rows):
            for k, poses, t, contact in rows:
                if k:
                    feedback(k, poses, t, contact)
        while True:
            now = self.clock.now()
            with self._lock:
                rows = monitor.rows_ready(self.view, now)
                verdict = self._interrupted_locked() or monitor.check(
                    self.view, now, {r: v[0] for r, v in self._link_state.items()})
                natural = monitor.over(now) and monitor.finished_by_bridges()
            publish(rows)
            if verdict is None and natural:
                verdict = (team_trial.END_MAX_STEPS, '')
            if verdict is not None:
                break
            self.clock.wait(POLL)
        reason, detail = verdict
        t_end = monitor.end_time if reason == team_trial.END_MAX_STEPS else now
        unanswered = []
        if reason != team_trial.END_MAX_STEPS:
            unanswered = self.stand_all()
        measured = self._measure(monitor, t_end, reason)
        with self._lock:
            publish(monitor.rows_ready(self.view, self.clock.now()))
        why = ''
        if predict is not None:
            predicted, why = predict(monitor.rows[0] if monitor.rows else None)
        summary = self._summary(monitor, reason, detail, measured, predicted, unanswered, t_end)
        return monitor.record(reason, t_end, measured, predicted,
                              summary + (f'; {why}' if why else ''))

    def _measure(self, monitor, t_end, reason):
        """The fitness measurement: the first tracked poses `settle_time` after the end (the
        robots stand by then); the latest ones if the tracker is silent."""
        s = self.settings
        found = []

        def measured():
            with self._lock:
                found.append(monitor.measure(self.view, t_end))
            return found[-1] is not None
        if reason != team_trial.END_TRACKER_SILENT and self.clock.wait(
                until=measured, timeout=s.settle_time + s.tracker_timeout + 1.0):
            return found[-1]
        with self._lock:
            return monitor.measure(self.view, t_end, final=True)

    def _summary(self, monitor, reason, detail, measured, predicted, unanswered, t_end):
        steps = monitor.max_steps if reason == team_trial.END_MAX_STEPS else monitor.begun(t_end)
        parts = [f'{steps} of {monitor.max_steps} gait cycles: {reason}'
                 + (f' ({detail})' if detail else '')]
        if measured is not None:
            fitness, poses, stamp = measured
            gap = team_trial.reality_gap(fitness, predicted)
            bx, by = (to_metres(v) for v in poses['box'])
            parts.append(f'measured fitness {fitness:.1f} (box at ({bx:.4f}, {by:.4f}) m, '
                         f'tracked {stamp - t_end:+.2f} s after the end), predicted '
                         f'{predicted:.1f}, reality gap '
                         + (f'{gap:+.3f}' if math.isfinite(gap) else 'undefined'))
        else:
            parts.append('no box pose to measure')
        skipped = monitor.skipped()
        gap_ms = monitor.worst_sent_gap() * 1e3
        parts.append(f'worst start offset between the robots {monitor.worst_offset()} pulses '
                     f'(first frames at most {gap_ms:.1f} ms apart; cycles skipped to keep the '
                     f'schedule: robot_a {skipped["a"]}, robot_b {skipped["b"]})')
        parts.append('both robots stand' if not unanswered else
                     f'{", ".join(unanswered)} did not answer stop (it stands on its own once its '
                     'Stamp hears nothing)')
        return '; '.join(parts)

    # --- status
    def status(self):
        """(level 'ok', 'warn' or 'error', message, {key: value}): deploy's diagnostics."""
        now = self.clock.now()
        with self._lock:
            ages = {e: self.view.age(e, now) for e in deploy.ENTITIES}
            links = {r: v[0] for r, v in self._link_state.items()}
            state, estop, monitor = self._state, self._estop, self._monitor
        unseen = [r for r in ROBOTS if not all(self.bridges.ready(r, s) for s in SERVICES)]
        silent = [deploy.NAMES[e] for e, a in ages.items() if a > self.settings.tracker_timeout]
        level = 'ok'
        if estop:
            level, message = 'error', f'e-stop engaged ({self.estop_topic})'
        elif silent or unseen or any(links.get(r) != 'up' for r in ROBOTS):
            level = 'warn'
            message = f'{state}: ' + ', '.join(
                [f'tracker silent: {", ".join(silent)}'] * bool(silent)
                + [f'no {self.bridges.service_name(r, "start")} or '
                   f'{self.bridges.service_name(r, "stop")} service' for r in unseen]
                + [f'robot_{r} link {links.get(r, "unknown")}' for r in ROBOTS
                   if links.get(r) != 'up'])
        else:
            message = state
        values = {'state': state, 'trials': self.trials, 'last_result': self.last_result,
                  'placement': self.settings.placement}
        for e, age in ages.items():
            values[f'tracker_{deploy.NAMES[e]}_age_s'] = 'never' if math.isinf(age) \
                else f'{age:.3f}'
        for r in ROBOTS:
            values[f'robot_{r}_link_state'] = links.get(r, 'unknown')
            values[f'robot_{r}_services'] = 'seen' if r not in unseen else 'not seen'
        if monitor is not None:
            values['step'] = monitor.begun(now)
            values['worst_offset_pulses'] = monitor.worst_offset()
        return level, message, values
