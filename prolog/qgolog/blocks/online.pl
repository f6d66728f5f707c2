:- module(qgolog_blocks_online,
          [ online_solve/2,             % +Request, -Result
            online_default_model/2,     % +Request, -Model
            online_simulation/3,        % +Request, +Domain, -Summary
            device_step/5               % +Scale, +Action, +Device0, -Outcome, -Device
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The moving-blocks robot online: act, sense, update, replan

The robot does not know the true counts.  It keeps, per column, an exact
belief (qgolog_qbelief_model: `interval`, the counts still possible, or
`probability`, a distribution over counts) and runs the generic online
executor (qgolog_golog_online) against an environment: the simulated world
(qgolog_blocks_sim_env) or a device program (qgolog_golog_device, device_step/5).

The robot's actions are declared in a small generated golog domain
(online_domain/3): `move(X,Y)` and the sensing action `observe(X)`,
declared with IndiGolog's `senses(observe(X), seen(X))`, so the agent
state also holds the golog state whose fluent `seen(X)` is the quality
last seen (qgolog_golog_online:domain_update/5).

**The policy** (agent_decision/2; docs/ONLINE.md has it rule by rule,
with the reasons and measured figures), in short: observe every column
once; stop at `goal` when every column is in its goal with probability
at least the confidence (1 under the interval model), at `unreachable`
when the goal is achievable with probability at most 1 - confidence
(blocks are conserved: the true total must lie in the goal's range);
else replan with the robust planner (qgolog_blocks_robust), act on its
plan penalised for ending a column above the top of the scale (where
the sensor cannot tell counts apart), and observe first when the
observation is worth its cost (value of information, achievability,
a look before a put that may pass the top, under noise a look at the
two columns of a move until their qualities are sure); with nothing to
move, observe the column least likely in its goal that looks can make
sure; without noise settle the question by an observation or a probe
(k equal moves, then a look), which is how a column above the top is
brought back into view; under noise probe too (k equal moves that bring
counts the sensor sees alike to a quality border, then looks until sure
of the quality; qgolog_blocks_online_probe), also before a put that may
take a column past the top; else gamble on the robust plan (and keep
to it), or stop `uncertain` when it has no moves.

The executor's step bound ends the run otherwise (`bound`).

Updates (agent_after/4): `observe(N)` seen as q conditions column N on
seeing q (noise as in qgolog_qbelief_noise); `move(F,T)` that succeeded
conditions F on holding at least one block, then takes from F and puts on
T; a failed move conditions F on being empty and changes nothing else.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(option)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(ordsets)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/interval)).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/online)).
:- use_module(library(qgolog/golog/device)).
:- use_module(library(qgolog/blocks/robust)).
:- use_module(library(qgolog/blocks/world)).
:- use_module(library(qgolog/blocks/sim_env)).
%   The robot's state and policy, with their exported predicates.
:- reexport(library(qgolog/blocks/online_agent),
            [ online_agent/6, online_agent/7, confidence_value/2,
              achievable_mass/4, agent_decision/2, agent_after/4,
              agent_beliefs/2, observation_gain/4, online_domain/3
            ]).
:- use_module(library(qgolog/blocks/online_agent),
            [ agent_in_domain/8, model_confidence/3, model_dist/3 ]).

:- multifile prolog:message//1.

                 /*******************************
                 *         ENVIRONMENTS         *
                 *******************************/

%!  device_step(+Scale, +Action, +Device0, -Outcome, -Device) is det.
%
%   The environment of a device program (docs/ONLINE.md): `move(F,T)` is
%   sent as `{"do":"move","from":F,"to":T}` and answered `{"ok":true}` or
%   `{"ok":false}`; `observe(N)` as `{"do":"observe","column":N}`, answered
%   `{"quality":Q}` with Q a quality of Scale.  Any other answer is a
%   fault.  The device term does not change.

device_step(Scale, Action, Device, Outcome, Device) :-
    action_request(Action, Request),
    device_request(Device, Request, Reply),
    reply_outcome(Scale, Action, Reply, Outcome).

action_request(move(F, T), _{do:move, from:F, to:T}).
action_request(observe(N), _{do:observe, column:N}).

reply_outcome(_, _, fault(Why), fault(Why)).
reply_outcome(Scale, Action, ok(Dict), Outcome) :-
    (   get_dict(error, Dict, Msg)
    ->  Outcome = fault(device_error(Msg))
    ;   action_reply(Scale, Action, Dict, Result)
    ->  Outcome = ok(Result)
    ;   Outcome = fault(bad_reply(Action, Dict))
    ).

action_reply(_, move(_, _), Dict, Ok) :-
    get_dict(ok, Dict, Ok),
    memberchk(Ok, [true, false]).
action_reply(Scale, observe(_), Dict, Q) :-
    get_dict(quality, Dict, Text),
    atom(Text),
    scale_quality_names(Scale, Names),
    memberchk(Text, Names),
    Q = Text.

sim_step(Action, Env0, Outcome, Env) :-
    sim_env_step(Action, Env0, Outcome, Env).

                 /*******************************
                 *             RUN              *
                 *******************************/

%!  online_solve(+Request:dict, -Result:dict) is det.
%
%   Run the online robot.  Request keys: `scale`, `goal` (qualities),
%   `model` (interval|probability), `noise`, `observe_cost`, `max_steps`,
%   and either `initial` (true counts of the simulated world) with `seed`,
%   or `device(Command)` with `device_timeout` (seconds).  Result (plain
%   JSON values): `events`, `final` (true counts, or null when a device
%   does not tell them), `achieved`, `moves`, `observations`, `stopped`
%   (goal|unreachable|bound|uncertain|device_fault), `fault` (a sentence,
%   on a device fault), `goal`, `model`, `noise`.

online_solve(Request, Result) :-
    must_be(dict, Request),
    Scale = Request.scale,
    Goal = Request.goal,
    get_dict(noise, Request, Noise),
    online_default_model(Request, Model),
    get_dict(observe_cost, Request, Cost),
    get_dict(max_steps, Request, MaxSteps),
    (   get_dict(confidence, Request, Confidence)
    ->  true
    ;   Confidence = 0.99
    ),
    online_agent(Scale, Model, Noise, Cost, Confidence, Goal, Agent0),
    Agent0 = agent(_, _, _, _, _, _, _, state(Domain, _), _),
    setup_call_cleanup(
        true,
        run_in_environment(Request, Agent0, Domain, MaxSteps, Run, Final),
        domain_unload(Domain)),
    run_result(Request, Run, Final, Result).

%!  online_simulation(+Request:dict, +Domain, -Summary:dict) is det.
%
%   Run the online robot on the simulated world of Request (the keys of
%   online_solve/2 with `initial` and `seed`; `model` and `confidence`
%   may be left out) in Domain, an online_domain/3 of as many columns
%   (made once and shared by many runs, e.g. by an experiment's worker).
%   Summary holds only the figures: `final`, `achieved` (booleans),
%   `moves`, `failed`, `observations`, `steps`, `stopped`.

online_simulation(Request, Domain, Summary) :-
    Scale = Request.scale,
    Goal = Request.goal,
    online_default_model(Request, Model),
    noise_value(Request.noise, E),
    (   get_dict(confidence, Request, Confidence)
    ->  true
    ;   Confidence = 0.99
    ),
    confidence_value(Confidence, Conf0),
    model_confidence(Model, Conf0, Conf),
    Cost = Request.observe_cost,
    agent_in_domain(Scale, Model, E, Cost, Conf, Goal, Domain, Agent0),
    sim_env_initial(Scale, Request.initial, E, Request.seed, Env0),
    online_run(agent_decision, agent_after, sim_step, Agent0-Env0,
               [max_steps(Request.max_steps), domain(Domain)], Run),
    run_environment(Run, Env),
    sim_env_counts(Env, Final),
    run_events(Run, Events),
    run_stopped(Run, Stopped),
    aggregate_all(count, member(event(_, move(_, _), _, _), Events), Moves),
    aggregate_all(count, member(event(_, move(_, _), ok(false), _), Events), Failed),
    length(Events, Steps),
    Observations is Steps - Moves,
    columns_achieved(Scale, Final, Goal, Achieved),
    Summary = _{final:Final, achieved:Achieved, moves:Moves, failed:Failed,
                observations:Observations, steps:Steps, stopped:Stopped}.

%!  online_default_model(+Request:dict, -Model) is det.
%
%   The model of Request, or when it has none the default: `probability`
%   when the noise is above 0 (it keeps the odds of border counts, which
%   repeated observations sharpen), else `interval`.

online_default_model(Request, Model) :-
    (   get_dict(model, Request, Model0), Model0 \== default
    ->  Model = Model0
    ;   get_dict(noise, Request, Noise),
        noise_value(Noise, E),
        E > 0
    ->  Model = probability
    ;   Model = interval
    ).

run_in_environment(Request, Agent0, Domain, MaxSteps, Run, Final) :-
    Scale = Request.scale,
    Options = [max_steps(MaxSteps), domain(Domain)],
    (   get_dict(device, Request, Command)
    ->  get_dict(device_timeout, Request, Timeout),
        setup_call_cleanup(
            device_open(Command, [timeout(Timeout)], Device),
            ( online_run(agent_decision, agent_after, device_step(Scale),
                         Agent0-Device, Options, Run),
              device_counts(Device, Run, Final)
            ),
            device_close(Device))
    ;   get_dict(seed, Request, Seed),
        sim_env_initial(Scale, Request.initial, Request.noise, Seed, Env0),
        online_run(agent_decision, agent_after, sim_step,
                   Agent0-Env0, Options, Run),
        run_environment(Run, Env),
        sim_env_counts(Env, Final)
    ).

%   Ask the device for its true counts at the end (optional request
%   {"do":"counts"} -> {"counts":[...]}); null when it cannot tell.
device_counts(Device, Run, Final) :-
    run_stopped(Run, Reason),
    (   Reason \= fault(_),
        device_request(Device, _{do:counts}, ok(Dict)),
        get_dict(counts, Dict, Counts),
        is_list(Counts),
        maplist(integer, Counts)
    ->  Final = Counts
    ;   Final = null
    ).

run_result(Request, Run, Final, Result) :-
    Scale = Request.scale,
    Goal = Request.goal,
    run_events(Run, Events),
    run_stopped(Run, Reason),
    run_agent(Run, Agent),
    agent_beliefs(Agent, Beliefs),
    online_default_model(Request, Model),
    maplist(event_json(Scale, Model), Events, JEvents),
    aggregate_all(count, member(event(_, move(_, _), ok(_), _), Events), Moves),
    aggregate_all(count, member(event(_, observe(_), sensed(_, _), _), Events), Observations),
    aggregate_all(count, member(event(_, move(_, _), ok(false), _), Events), Failed),
    (   is_list(Final), length(Final, N), length(Goal, N)
    ->  columns_achieved(Scale, Final, Goal, Achieved)
    ;   Achieved = null
    ),
    maplist(belief_json(Scale, Model), Beliefs, JBeliefs),
    stopped_json(Reason, Stopped, Extra),
    NoiseF is float(Request.noise),
    Result0 = _{events:JEvents, final:Final, achieved:Achieved,
                moves:Moves, observations:Observations, failed:Failed,
                stopped:Stopped, goal:Goal, model:Model,
                noise:NoiseF, believed:JBeliefs},
    put_dict(Extra, Result0, Result).

stopped_json(fault(Why), device_fault, _{fault:Text}) :-
    !,
    fault_text(Why, Text).
stopped_json(Reason, Reason, _{}).

%!  fault_text(+Why, -Text:string) is det.

fault_text(timeout(T), Text) :-
    format(string(Text), "the device did not answer within ~w s", [T]).
fault_text(closed, "the device closed its output (it exited or died)").
fault_text(malformed(Line), Text) :-
    format(string(Text), "the device answered with malformed JSON: ~q", [Line]).
fault_text(device_error(Msg), Text) :-
    format(string(Text), "the device reported an error: ~w", [Msg]).
fault_text(bad_reply(Action, Dict), Text) :-
    with_output_to(string(J), json_dict_text(Dict)),
    format(string(Text), "the device gave an unexpected answer to ~q: ~s", [Action, J]).

json_dict_text(Dict) :-
    catch(json_write_dict(current_output, Dict, [width(0)]), _, print(Dict)).

event_json(Scale, Model, event(Step, Action, Outcome0, Agent), J) :-
    (   Outcome0 = sensed(_, Outcome)
    ->  true
    ;   Outcome = Outcome0
    ),
    agent_beliefs(Agent, Beliefs),
    maplist(belief_json(Scale, Model), Beliefs, JB),
    action_json(Action, Outcome, J0),
    put_dict(_{step:Step, belief:JB}, J0, J).

action_json(Action, Outcome, J) :-
    action_fields(Action, J0),
    (   Outcome = fault(Why)
    ->  fault_text(Why, Text),
        J1 = _{fault:Text}
    ;   Outcome = ok(Result),
        Action = move(_, _)
    ->  J1 = _{ok:Result}
    ;   Outcome = ok(Result)
    ->  J1 = _{seen:Result}
    ),
    put_dict(J1, J0, J).

action_fields(move(F, T), _{action:move, from:F, to:T}).
action_fields(observe(N), _{action:observe, column:N}).

%   A column's belief as JSON: null (not seen yet), or the possible counts
%   low..high, the main belief and the degrees (floats).
belief_json(_, _, unknown, null) :-
    !.
belief_json(Scale, Model, B, _{low:L, high:H, main:Main, degrees:Degrees}) :-
    model_dist(Model, B, Dist),
    Dist = [L-_|_],
    last(Dist, H-_),
    model_main(Model, Scale, B, Main),
    model_degrees(Model, Scale, B, Pairs),
    include(positive_pair, Pairs, Positive),
    maplist(float_pair, Positive, FPairs),
    dict_pairs(Degrees, _, FPairs).

positive_pair(_-D) :-
    D > 0.

float_pair(Q-D, Q-F) :-
    F is float(D).
