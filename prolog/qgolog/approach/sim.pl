:- module(qgolog_approach_sim,
          [ distance_scale/1,           % -Scale
            approach_env_initial/5,     % +Distance, +Noise, +Slip, +Seed, -Env
            approach_env_step/4,        % +Action, +Env0, -Outcome, -Env
            approach_env_distance/2,    % +Env, -Distance
            approach_env_holding/2,     % +Env, -Holding
            approach_online/4           % +File, +Proc, +Options, -Result
          ]).

/** <module> The approach domain online: a simulated object at a distance

The second graded-belief domain of QGolog (domains/approach.pl): a robot
approaches an object whose distance, in odometry steps, it sees only as a
quality of the distance scale

    touching 0, near 1-4, far 5-8

(a qbelief scale; the sensor sees anything beyond 8 as far).  This module
is the simulated world for it, an environment for the generic online
executor (qgolog_golog_online), and runs a procedure of the domain online with a
program policy (qgolog_golog_online:program_decision/2).  It uses golog/ and
qbelief/ only.

The environment `aenv(Distance, E, Slip, X, Holding)` answers the
domain's actions on its one object:

  - `forward(O)`: one step nearer, unless already touching; with
    probability Slip the wheels slip and the robot does not move (its
    odometry does not notice); outcome `ok(true)`;
  - `back(O)`: one step away; `ok(true)`;
  - `look(O)`: `ok(Quality)`, the distance's quality, at an interval
    border the neighbouring one with probability E (qgolog_qbelief_noise);
  - `grasp(O)`: `ok(true)` and the object is held when touching, else
    `ok(false)`;
  - any other action of the domain (e.g. `recalibrate(O)`, which only
    changes beliefs): `ok(true)`.

X is the state of a Park-Miller generator, so runs are reproducible from
the seed.

    ?- approach_online('domains/approach.pl', careful,
                       [distance(6), slip(0.3), seed(2)], R).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/online)).

:- multifile prolog:message//1.

%!  distance_scale(-Scale) is det.
%
%   The scale of distances: touching 0, near 1-4, far 5-8.

distance_scale(scale{name:distance,
                     qualities:[q(touching, 0, 0), q(near, 1, 4), q(far, 5, 8)]}).

%!  approach_env_initial(+Distance:nonneg, +Noise, +Slip, +Seed:integer, -Env) is det.
%
%   @error qgolog(bad_noise(Noise)); qgolog(bad_slip(Slip)) unless
%   0 =< Slip < 1.

approach_env_initial(Distance, Noise, Slip, Seed, aenv(Distance, E, S, X, false)) :-
    must_be(nonneg, Distance),
    must_be(integer, Seed),
    noise_value(Noise, E),
    (   number(Slip), Slip >= 0, Slip < 1
    ->  S is rationalize(Slip)
    ;   throw(error(qgolog(bad_slip(Slip)), _))
    ),
    X is 1 + ((Seed * 2654435761 + 12345) mod 2147483646).

%!  approach_env_step(+Action, +Env0, -Outcome, -Env) is det.
%
%   Do Action in the simulated world (module documentation).

approach_env_step(forward(_), aenv(D0, E, S, X0, H), ok(true), aenv(D, E, S, X, H)) :-
    !,
    uniform(X0, U, X),
    (   D0 > 0, U >= S
    ->  D is D0 - 1
    ;   D = D0
    ).
approach_env_step(back(_), aenv(D0, E, S, X, H), ok(true), aenv(D, E, S, X, H)) :-
    !,
    D is D0 + 1.
approach_env_step(look(_), aenv(D, E, S, X0, H), ok(Q), aenv(D, E, S, X, H)) :-
    !,
    distance_scale(Scale),
    uniform(X0, U, X),
    seen_quality_sample(Scale, E, D, U, Q).
approach_env_step(grasp(_), aenv(D, E, S, X, H0), ok(Ok), aenv(D, E, S, X, H)) :-
    !,
    (   D =:= 0
    ->  Ok = true,
        H = true
    ;   Ok = false,
        H = H0
    ).
approach_env_step(_, Env, ok(true), Env).

uniform(X0, U, X) :-
    X is (16807 * X0) mod 2147483647,
    U is X / 2147483647.

%!  approach_env_distance(+Env, -Distance) is det.
%!  approach_env_holding(+Env, -Holding:boolean) is det.

approach_env_distance(aenv(D, _, _, _, _), D).
approach_env_holding(aenv(_, _, _, _, H), H).

%!  approach_online(+File, +Proc, +Options, -Result:dict) is det.
%
%   Load the domain File and run its procedure Proc online against the
%   simulated world.  Options: `distance(D)` (true initial distance,
%   default 8), `noise(E)` (default 0), `slip(P)` (default 0), `seed(S)`
%   (default 1), `max_steps(N)` (default 100).  Result:
%   `_{events:[_{step, action, result, state}], stopped, distance,
%   holding, steps}` with plain JSON values (`state` maps fluents to
%   values).
%
%   @error qgolog(no_procedure(Proc)) when the domain has no such
%   procedure.

approach_online(File, Proc, Options, Result) :-
    must_be(list, Options),
    option(distance(D0), Options, 8),
    option(noise(Noise), Options, 0),
    option(slip(Slip), Options, 0),
    option(seed(Seed), Options, 1),
    option(max_steps(Max), Options, 100),
    approach_env_initial(D0, Noise, Slip, Seed, Env0),
    domain_load(File, Domain),
    setup_call_cleanup(
        true,
        run_procedure(Domain, Proc, Env0, Max, Result),
        domain_unload(Domain)).

run_procedure(Domain, Proc, Env0, Max, Result) :-
    (   callable(Proc),
        domain_procedure(Domain, Proc, _)
    ->  true
    ;   throw(error(qgolog(no_procedure(Proc)), _))
    ),
    initial_state(Domain, State0),
    program_agent(Domain, Proc, State0, Agent0),
    online_run(program_decision, program_update, approach_env_step,
               Agent0-Env0, [max_steps(Max), domain(Domain)], Run),
    run_events(Run, Events),
    run_stopped(Run, Reason),
    run_environment(Run, Env),
    maplist(event_dict, Events, JEvents),
    approach_env_distance(Env, D),
    approach_env_holding(Env, H),
    length(Events, Steps),
    format(string(Stopped), "~q", [Reason]),
    Result = _{events:JEvents, stopped:Stopped, distance:D, holding:H,
               steps:Steps}.

event_dict(event(Step, Action, Outcome0, Agent), _{step:Step, action:A, result:R, state:S}) :-
    format(string(A), "~q", [Action]),
    (   Outcome0 = sensed(_, ok(V))
    ->  true
    ;   Outcome0 = ok(V)
    ->  true
    ;   V = Outcome0
    ),
    json_plain(V, R),
    program_agent_state(Agent, State),
    state_pairs(State, Pairs),
    maplist(pair_json, Pairs, JPairs),
    dict_pairs(S, _, JPairs).

pair_json(F-V, K-J) :-
    format(atom(K), "~q", [F]),
    json_plain(V, J).

json_plain(V, J) :-
    (   rational(V), \+ integer(V)
    ->  J is float(V)
    ;   ( number(V) ; atom(V) )
    ->  J = V
    ;   format(string(J), "~q", [V])
    ).

prolog:message(error(qgolog(bad_slip(Slip)), _)) -->
    [ 'Bad slip probability ~q: it must be a number at least 0 and below 1.'-[Slip] ].
