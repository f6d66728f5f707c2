:- module(qgolog_blocks_sim_env,
          [ sim_env_initial/5,          % +Scale, +Counts, +Noise, +Seed, -Env
            sim_env_step/4,             % +Action, +Env0, -Outcome, -Env
            sim_env_counts/2,           % +Env, -Counts
            uniform_next/3              % +Seed0, -U, -Seed
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The simulated moving-blocks world as an online environment

The environment holds the true counts (qgolog_blocks_world) and answers the two
actions of an online robot:

  - `move(From, To)`: the move is done in the world; the outcome is
    `ok(true)`, or `ok(false)` when From was truly empty (nothing moved);
  - `observe(N)`: the outcome is `ok(Quality)`, the quality the robot
    sees for column N now, with border noise E (qgolog_qbelief_noise: near an
    interval border the neighbouring quality is seen with probability E).

The environment is a term passed explicitly, `sim(Scale, Counts, E, X)`,
where X is the state of its own pseudo-random generator (Park-Miller,
X' = 16807 X mod 2^31-1, started from a scrambled seed), so a run is
reproducible from its seed and independent of any global random state.

    ?- paper_scale(S), sim_env_initial(S, [5,3], 0, 7, E0),
       sim_env_step(observe(1), E0, O, _).
    O = ok(medium).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/blocks/world)).

%!  sim_env_initial(+Scale, +Counts:list(nonneg), +Noise, +Seed:integer, -Env) is det.
%
%   A simulated world with true Counts, observation noise Noise (0 =< Noise
%   < 1/2) and random seed Seed.
%
%   @error qgolog(bad_noise(Noise)).

sim_env_initial(Scale, Counts, Noise, Seed, sim(Scale, Counts, E, X)) :-
    must_be(list(nonneg), Counts),
    must_be(integer, Seed),
    noise_value(Noise, E),
    X is 1 + ((Seed * 2654435761 + 12345) mod 2147483646).

%!  sim_env_step(+Action, +Env0, -Outcome, -Env) is det.
%
%   Do Action (module documentation) in the world.
%
%   @error domain_error(online_action, Action) for any other action.

sim_env_step(move(From, To), sim(S, C0, E, X), ok(Ok), sim(S, C, E, X)) :-
    !,
    execute_move(move(From, To), C0, C, Ok).
sim_env_step(observe(N), sim(S, C, E, X0), ok(Quality), sim(S, C, E, X)) :-
    integer(N),
    nth1(N, C, Count),
    !,
    uniform_next(X0, U, X),
    seen_quality_sample(S, E, Count, U, Quality).
sim_env_step(Action, _, _, _) :-
    domain_error(online_action, Action).

%!  sim_env_counts(+Env, -Counts) is det.
%
%   The true counts of the simulated world.

sim_env_counts(sim(_, Counts, _, _), Counts).

%!  uniform_next(+Seed0:integer, -U:float, -Seed:integer) is det.
%
%   One step of the Park-Miller generator: U in (0,1).

uniform_next(X0, U, X) :-
    X is (16807 * X0) mod 2147483647,
    U is X / 2147483647.
