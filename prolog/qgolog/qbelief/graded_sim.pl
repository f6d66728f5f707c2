:- module(qgolog_qbelief_graded_sim,
          [ graded_world_initial/3,     % +Domain, +Options, -World
            graded_world_step/4,        % +Action, +World0, -Outcome, -World
            graded_world_truth/2,       % +World, -Pairs
            graded_world_fluents/2,     % +World, -Pairs
            graded_world_log/2,         % +World, -Truths
            graded_online/4             % +File, +Proc, +Options, -Result
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> A simulated world for any graded domain

A graded domain (docs/GRADED.md) declares hidden integer quantities, how
actions change them (graded_effect/3,4) and which actions sense them
(graded_senses/2,3).  This module is the world behind such a domain: it
holds the *true* count of every quantity instance and answers the
domain's actions, as an environment of the generic online executor
(qgolog_golog_online:online_run/6).  It reads the domain only through
the facts the generator writes (qgolog_qbelief_graded_sensing).

  - **Initial truth.** Given by the option `true([H-N, ...])`; any other
    quantity H is drawn uniformly from the interval of the quality it is
    initially seen as (graded_initially/2, i.e. the initial belief(H)),
    or from the whole scale 0..top if it has none.
  - **The truth as a belief.** Before each action the world builds the
    domain state in which every graded quantity is *believed exactly at
    its true count*, in the fluents of the domain's model.  Paper:
    degree 1 for the quality whose interval holds the count (the top
    quality above the scale), belief_position at its prototype.
    Interval: belief_low = belief_high = the count; probability:
    belief_distribution = [Count-1]; for both, degree 1 for the
    quality of the count, or degree_above = 1 and belief `above` for a
    count above the top of the scale.  The ordinary fluents hold their
    true values (the world's own progression of the domain's laws).
  - **Failure.** An action whose precondition (poss/2) does not hold in
    that state fails: nothing happens, the result is `failed`.  So
    `neg(believed(height(X), zero))` makes a move from a truly empty
    column fail, and `degree(distance(O), touching) =:= 1` makes a grasp
    away from the object fail.  The agent does not notice (open loop).
  - **Effects.** Otherwise every graded_effect of the action whose
    condition holds in that state changes the true count by K; a count
    never goes below 0 (it saturates there) and may exceed the top of the
    scale (it is then seen as the top quality).  With the option
    `slip(P)` an action with graded effects slips with probability P:
    its graded effects do not happen (result `slipped`; the agent does
    not notice).  The ordinary fluents progress by the domain's laws.
  - **Sensing.** An action declared `graded_senses(A, H, noise(E))`
    returns the quality of H's true count, at an interval border the
    neighbouring quality with probability E (qgolog_qbelief_noise); the
    option `noise(E)` overrides every sensor's E (the agent's exact
    model still conditions on the declared E).  Other actions return
    `true`.
  - **Reproducible.** All draws come from a Park-Miller generator held in
    the world term, seeded by `seed(S)` (default 1).

    ?- graded_online('domains/approach.pl', careful,
                     [true(['distance(cup)'-6]), slip(0.3), seed(2)], R).

An exact-model agent whose belief the world contradicts (an action
that failed or slipped unnoticed moved its belief away from the truth,
or the sensor is noisier than declared) may see a quality no possible
count gives: the run then stops with the error of
qgolog_qbelief_graded_sensing (graded_inconsistent_observation), as
the blocks robot's model_observe/6 does.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(library(aggregate)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/graded), [with_graded_model/2]).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/online)).

:- multifile prolog:message//1.

%   world(Domain, Truth, State, Noise, Slip, X, Log)
%     Truth  [t(H, Id, Count), ...] in declaration order
%     State  the domain state of the world's ordinary fluents
%     Noise  none or a rational overriding every sensor's noise
%     X      Park-Miller state
%     Log    the truth after each step, latest first

%!  graded_world_initial(+Domain, +Options, -World) is det.
%
%   The initial world of the loaded graded Domain (module documentation).
%   Options: `true(Pairs)` (Pairs `H-N`, N a nonneg integer, H a
%   quantity instance of the domain), `seed(S)` (integer, default 1),
%   `slip(P)` (0 =< P < 1, default 0), `noise(E)` (default: each
%   sensor's declared noise).
%
%   @error qgolog(graded_sim_no_quantity) if Domain declares no graded
%   quantity; qgolog(graded_sim_unknown_quantity(H, Hs)) for a true
%   value of a term that is none; qgolog(graded_sim_bad_count(H, N));
%   qgolog(bad_slip(P)); qgolog(bad_noise(E)).

graded_world_initial(Domain, Options, world(Domain, Truth, State, Noise, Slip, X, [])) :-
    must_be(atom, Domain),
    must_be(list, Options),
    option(true(Given), Options, []),
    must_be(list, Given),
    option(seed(Seed), Options, 1),
    must_be(integer, Seed),
    option(slip(Slip0), Options, 0),
    slip_value(Slip0, Slip),
    (   option(noise(Noise0), Options)
    ->  noise_value(Noise0, Noise)
    ;   Noise = none
    ),
    findall(H-Id, world_fact(Domain, qgolog_graded_sim_quantity(H, Id)), HIds),
    (   HIds == []
    ->  throw(error(qgolog(graded_sim_no_quantity), _))
    ;   true
    ),
    pairs_keys(HIds, Hs),
    maplist(given_checked(Hs), Given),
    initial_state(Domain, State),
    X0 is 1 + ((Seed * 2654435761 + 12345) mod 2147483646),
    foldl(initial_truth(Domain, State, Given), HIds, Truth, X0, X).

slip_value(Slip0, Slip) :-
    (   number(Slip0), Slip0 >= 0, Slip0 < 1
    ->  Slip is rationalize(Slip0)
    ;   throw(error(qgolog(bad_slip(Slip0)), _))
    ).

given_checked(Hs, Pair) :-
    (   Pair = H-N
    ->  true
    ;   type_error(quantity_count_pair, Pair)
    ),
    (   ground(H),
        memberchk(H, Hs)
    ->  true
    ;   throw(error(qgolog(graded_sim_unknown_quantity(H, Hs)), _))
    ),
    (   integer(N), N >= 0
    ->  true
    ;   throw(error(qgolog(graded_sim_bad_count(H, N)), _))
    ).

initial_truth(Domain, State, Given, H-Id, t(H, Id, N), X0, X) :-
    (   memberchk(H-N0, Given)
    ->  N = N0,
        X = X0
    ;   qualities(Domain, Id, _, Qs),
        (   state_value(State, belief(H), Seen),
            memberchk(q(Seen, Low, High), Qs)
        ->  true
        ;   Low = 0,
            last(Qs, q(_, _, High))
        ),
        uniform(X0, U, X),
        N is Low + min(High - Low, floor(U * (High - Low + 1)))
    ).

%   A fact the generator wrote into the domain (none if it wrote none).

world_fact(Domain, Goal) :-
    functor(Goal, Name, Arity),
    current_predicate(Domain:Name/Arity),
    bounded_call(Domain, Goal).

qualities(Domain, Id, G, Qs) :-
    once(world_fact(Domain, qgolog_graded_sim_scale(Id, G, Qs))).

uniform(X0, U, X) :-
    X is (16807 * X0) mod 2147483647,
    U is X / 2147483647.

%!  graded_world_step(+Action, +World0, -Outcome, -World) is det.
%
%   Do the ground Action in the world (module documentation).  Outcome
%   is `ok(Quality)` for a sensing action, else `ok(true)`,
%   `ok(failed)` or `ok(slipped)`.

graded_world_step(Action, world(D, T0, S0, Noise, Slip, X0, Log),
                  ok(Result), world(D, T, S, Noise, Slip, X, [T|Log])) :-
    truth_state(D, T0, S0, TS),
    (   action_possible(D, Action, TS)
    ->  findall(H-K,
                ( world_fact(D, qgolog_graded_sim_effect(Action, H, K, Cond)),
                  holds(D, Cond, TS) ),
                Effects),
        (   Effects \== [],
            Slip > 0
        ->  uniform(X0, U, X1),
            (   U < Slip
            ->  Done = slipped
            ;   Done = true
            )
        ;   X1 = X0,
            Done = true
        ),
        (   Done == true
        ->  foldl(effect_applied, Effects, T0, T)
        ;   T = T0
        ),
        state_after(D, Action, TS, S),
        sensed_result(D, Action, T, Noise, Done, X1, Result, X)
    ;   T = T0,
        S = S0,
        X = X0,
        Result = failed
    ).

effect_applied(H-K, T0, T) :-
    (   selectchk(t(H, Id, N0), T0, t(H, Id, N), T1)
    ->  N is max(0, N0 + K),
        T = T1
    ;   T = T0
    ).

sensed_result(D, Action, T, Noise, Done, X0, Result, X) :-
    (   once(world_fact(D, qgolog_graded_sim_sensor(Action, H, E0))),
        memberchk(t(H, Id, N), T)
    ->  (   Noise == none
        ->  E = E0
        ;   E = Noise
        ),
        qualities(D, Id, _, Qs),
        uniform(X0, U, X),
        seen_quality_sample(scale{name:graded, qualities:Qs}, E, N, U, Result)
    ;   Result = Done,
        X = X0
    ).

%   The world's state with every graded quantity believed exactly at its
%   true quality.

truth_state(D, Truth, S0, S) :-
    foldl(truth_pairs(D), Truth, Pairs, []),
    state_update(S0, Pairs, S).

truth_pairs(D, t(H, Id, N), Pairs0, Pairs) :-
    qualities(D, Id, G, Qs),
    model_truth(G, Qs, H, N, Own, J, Q),
    findall(degree(H, Qk)-Dk,
            ( nth0(K, Qs, q(Qk, _, _)),
              ( K == J -> Dk = 1 ; Dk = 0 ) ),
            Degrees),
    append(Degrees, Pairs, Rest),
    append([belief(H)-Q|Own], Rest, Pairs0).

%   model_truth(+G, +Qs, +H, +N, -Own, -J, -Q): the model's own fluents
%   Own of H believed exactly at count N, J the index of the quality of
%   degree 1 (none above the top of an exact model), Q the main belief.
%   G is the paper model's granularity or the exact model's name
%   (qgolog_qbelief_graded_sensing).
model_truth(G, Qs, H, N, [belief_position(H)-P], J, Q) :-
    integer(G),
    !,
    (   count_index(Qs, N, J0)
    ->  J = J0
    ;   length(Qs, L),
        J is L - 1
    ),
    nth0(J, Qs, q(Q, _, _)),
    P is G*J.
model_truth(Model, Qs, H, N, Own, J, Q) :-
    (   count_index(Qs, N, J)
    ->  nth0(J, Qs, q(Q, _, _)),
        Above = 0
    ;   J = none,
        Q = above,
        Above = 1
    ),
    exact_truth(Model, H, N, Own0),
    Own = [degree_above(H)-Above|Own0].

exact_truth(interval, H, N, [belief_low(H)-N, belief_high(H)-N]).
exact_truth(probability, H, N, [belief_distribution(H)-[N-1]]).

count_index(Qs, N, J) :-
    nth0(J, Qs, q(_, Low, High)),
    N >= Low,
    N =< High,
    !.

%!  graded_world_truth(+World, -Pairs) is det.
%
%   Pairs `H-Count`, the true count of every quantity instance.

graded_world_truth(world(_, T, _, _, _, _, _), Pairs) :-
    truth_list_pairs(T, Pairs).

truth_list_pairs(T, Pairs) :-
    findall(H-N, member(t(H, _, N), T), Pairs).

%!  graded_world_log(+World, -Truths:list) is det.
%
%   The truth (as graded_world_truth/2) after each step, in order.

graded_world_log(world(_, _, _, _, _, _, Log), Truths) :-
    reverse(Log, Ts),
    maplist(truth_list_pairs, Ts, Truths).

%!  graded_world_fluents(+World, -Pairs) is det.
%
%   The true values `F-V` of the world's ordinary fluents (all but the
%   belief fluents of the graded quantities: degree/2, belief/1, seen/1
%   and the model's own, belief_position/1, belief_low/1, belief_high/1,
%   belief_distribution/1, degree_above/1).

graded_world_fluents(world(_, T, S, _, _, _, _), Pairs) :-
    state_pairs(S, Pairs0),
    exclude(graded_pair(T), Pairs0, Pairs).

graded_pair(T, F-_) :-
    graded_fluent(F, H),
    memberchk(t(H, _, _), T).

graded_fluent(degree(H, _), H).
graded_fluent(belief(H), H).
graded_fluent(belief_position(H), H).
graded_fluent(seen(H), H).
graded_fluent(belief_low(H), H).
graded_fluent(belief_high(H), H).
graded_fluent(belief_distribution(H), H).
graded_fluent(degree_above(H), H).

                 /*******************************
                 *       RUNNING A PROGRAM      *
                 *******************************/

%!  graded_online(+File, +Proc, +Options, -Result:dict) is det.
%
%   Load the graded domain File and run its procedure Proc online (the
%   program is the policy: qgolog_golog_online:program_decision/2)
%   against the simulated world.  Options: those of
%   graded_world_initial/3, `max_steps(N)` (default 100) and
%   `model(M)` (load the domain with the belief model M, paper,
%   interval or probability, whatever its graded_model/1 says:
%   with_graded_model/2).  Result has plain JSON values:
%
%       _{events: [_{step, action, result, truth, beliefs, fluents}],
%         stopped, steps, failed, slipped, truth, fluents}
%
%   `truth` maps quantities to true counts, `beliefs` maps them to
%   `_{belief, degrees}` (the agent's, after the step; degrees above 0
%   only, with the key `above` for the share above the top of the
%   scale of the exact models; and for them `counts`, the possible
%   counts as a string, "2..4" or "3:1/10 4:9/10"), `fluents` the
%   agent's other fluents (at
%   the top level: the world's true ones).
%
%   @error qgolog(no_procedure(Proc)) when the domain has no such
%   procedure; qgolog(unknown_model(M, Names)) for a bad model; the
%   errors of graded_world_initial/3.

graded_online(File, Proc, Options, Result) :-
    must_be(list, Options),
    option(max_steps(Max), Options, 100),
    must_be(nonneg, Max),
    (   option(model(Model), Options)
    ->  Load = with_graded_model(Model, domain_load(File, Domain))
    ;   Load = domain_load(File, Domain)
    ),
    setup_call_cleanup(
        Load,
        run_procedure(Domain, Proc, Options, Max, Result),
        domain_unload(Domain)).

run_procedure(Domain, Proc, Options, Max, Result) :-
    (   callable(Proc),
        domain_procedure(Domain, Proc, _)
    ->  true
    ;   format(string(Text), "~q", [Proc]),
        throw(error(qgolog(no_procedure(Text)), _))
    ),
    graded_world_initial(Domain, Options, World0),
    initial_state(Domain, State0),
    program_agent(Domain, Proc, State0, Agent0),
    online_run(program_decision, program_update, graded_world_step,
               Agent0-World0, [max_steps(Max), domain(Domain)], Run),
    run_events(Run, Events),
    run_stopped(Run, Reason),
    run_environment(Run, World),
    graded_world_log(World, Truths),
    World = world(_, T, _, _, _, _, _),
    maplist(event_dict(T), Events, Truths, JEvents),
    length(Events, Steps),
    aggregate_all(count, ( member(E, JEvents), E.result == failed ), Failed),
    aggregate_all(count, ( member(E, JEvents), E.result == slipped ), Slipped),
    graded_world_truth(World, TruthPairs),
    graded_world_fluents(World, FluentPairs),
    format(string(Stopped), "~q", [Reason]),
    json_object(TruthPairs, TruthDict),
    json_object(FluentPairs, FluentDict),
    Result = _{events:JEvents, stopped:Stopped, steps:Steps, failed:Failed,
               slipped:Slipped, truth:TruthDict, fluents:FluentDict}.

event_dict(T, event(Step, Action, Outcome0, Agent), Truth,
           _{step:Step, action:A, result:R, truth:TD, beliefs:BD, fluents:FD}) :-
    format(string(A), "~q", [Action]),
    (   Outcome0 = sensed(_, ok(V))
    ->  true
    ;   Outcome0 = ok(V)
    ->  true
    ;   V = Outcome0
    ),
    json_plain(V, R),
    json_object(Truth, TD),
    program_agent_state(Agent, State),
    state_pairs(State, Pairs),
    findall(HK-BDict,
            ( member(t(H, _, _), T),
              format(atom(HK), "~q", [H]),
              ( memberchk(belief(H)-B0, Pairs) -> json_plain(B0, B) ; B = null ),
              findall(Q-Dg,
                      (   member(degree(H, Q)-Dg, Pairs)
                      ;   member(degree_above(H)-Dg, Pairs),
                          Q = above
                      ),
                      DPairs0),
              exclude([_-Dx]>>(Dx =:= 0), DPairs0, DPairs),
              json_object(DPairs, DD),
              (   belief_counts(Pairs, H, Counts)
              ->  BDict = _{belief:B, degrees:DD, counts:Counts}
              ;   BDict = _{belief:B, degrees:DD}
              ) ),
            BPairs),
    dict_pairs(BD, _, BPairs),
    exclude(graded_pair(T), Pairs, Others),
    json_object(Others, FD).

%   belief_counts(+Pairs, +H, -Text): the counts an exact model holds
%   possible, "2..4" (interval) or "3:1/10 4:9/10" (probability).
belief_counts(Pairs, H, Text) :-
    (   memberchk(belief_low(H)-L, Pairs),
        memberchk(belief_high(H)-U, Pairs),
        integer(L), integer(U)
    ->  (   L =:= U
        ->  format(string(Text), "~w", [L])
        ;   format(string(Text), "~w..~w", [L, U])
        )
    ;   memberchk(belief_distribution(H)-Dist, Pairs),
        is_list(Dist)
    ->  maplist([N-P, W]>>( rational(P, A, B),
                            (   B =:= 1
                            ->  format(string(W), "~w:~w", [N, A])
                            ;   format(string(W), "~w:~w/~w", [N, A, B])
                            ) ),
                Dist, Ws),
        atomic_list_concat(Ws, ' ', Atom),
        atom_string(Atom, Text)
    ).

json_object(Pairs, Dict) :-
    maplist(pair_json, Pairs, JPairs),
    dict_pairs(Dict, _, JPairs).

pair_json(F-V, K-J) :-
    (   atom(F)
    ->  K = F
    ;   format(atom(K), "~q", [F])
    ),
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
prolog:message(error(qgolog(graded_sim_no_quantity), _)) -->
    [ 'The domain declares no graded quantity, so there is nothing to simulate (declare one with graded/2).' ].
prolog:message(error(qgolog(graded_sim_unknown_quantity(H, Hs)), _)) -->
    { maplist([X, Y]>>format(atom(Y), "~q", [X]), Hs, Ts),
      atomic_list_concat(Ts, ', ', List) },
    [ '~p is not a graded quantity of the domain (it has: ~w).'-[H, List] ].
prolog:message(error(qgolog(graded_sim_bad_count(H, N)), _)) -->
    [ 'The true value ~p of ~p must be a non-negative integer.'-[N, H] ].
