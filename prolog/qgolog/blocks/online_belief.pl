:- module(qgolog_blocks_online_belief,
          [ online_agent/6,             % +Scale, +Model, +Noise, +Cost, +Goal, -Agent
            online_agent/7,             % +Scale, +Model, +Noise, +Cost, +Confidence, +Goal, -Agent
            agent_in_domain/8,          % +Scale, +Model, +E, +Cost, +Conf, +Goal, +Domain, -Agent
            confidence_value/2,         % +Confidence, -Conf
            model_confidence/3,         % +Model, +Confidence, -Conf
            model_dist/3,               % +Model, +Belief, -Dist
            goal_mass/4,                % +Scale, +Goal, +Dist, -Mass
            observation_outcomes/3,     % +Agent, +Column, -Outcomes
            agent_after/4,              % +Action, +Outcome, +Agent0, -Agent
            agent_beliefs/2,            % +Agent, -Beliefs
            online_domain/3,            % +Columns, +Scale, -Domain
            replace_nth1/4              % +I, +List0, +X, -List
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot's state: exact beliefs and their updates

The agent term of qgolog_blocks_online_agent (the policy) and
qgolog_blocks_online_probe (the probes under noise): its construction
(online_agent/7), its exact beliefs per column and their updates after
each action (agent_after/4), and the outcomes an observation may have
(observation_outcomes/3).  docs/ONLINE.md describes the updates.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/interval)).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/online)).

:- multifile prolog:message//1.

                 /*******************************
                 *            AGENT             *
                 *******************************/

%   agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, GologState, Intent)
%   Intent: the actions of a probe still to do (rules 8, 11 and 12 of
%   the policy): moves, `observe(C)` and `settle(C, L)` (look at C until
%   sure of its quality, at most L more times), possibly followed by the
%   mark `gambled` (rule 12: the robot has taken its last gamble and
%   acts on the robust plan from then on).
%   Beliefs: one entry per column, `unknown` or a belief of Model.

%!  online_agent(+Scale, +Model, +Noise, +Cost, +Goal:list(atom), -Agent) is det.
%!  online_agent(+Scale, +Model, +Noise, +Cost, +Confidence, +Goal:list(atom), -Agent) is det.
%
%   The robot before its first observation.  Model is `interval` or
%   `probability`; Noise the observation noise it assumes; Cost the cost
%   of one observation, in probability of success; Confidence (default
%   0.99) the probability of its goal quality that every column must
%   have for the robot to stop at the goal (rule 2 of the policy).
%
%   @error qgolog(online_model(Model)) for another model;
%   qgolog(bad_noise(Noise)); qgolog(bad_observe_cost(Cost));
%   qgolog(bad_confidence(Confidence)) unless 0 < Confidence =< 1.

online_agent(Scale, Model, Noise, Cost, Goal, Agent) :-
    online_agent(Scale, Model, Noise, Cost, 0.99, Goal, Agent).

online_agent(Scale, Model, Noise, Cost, Confidence, Goal, Agent) :-
    (   memberchk(Model, [interval, probability])
    ->  true
    ;   throw(error(qgolog(online_model(Model)), _))
    ),
    noise_value(Noise, E),
    (   number(Cost), Cost >= 0
    ->  true
    ;   throw(error(qgolog(bad_observe_cost(Cost)), _))
    ),
    confidence_value(Confidence, Conf0),
    model_confidence(Model, Conf0, Conf),
    must_be(list, Goal),
    maplist(goal_check(Scale), Goal),
    length(Goal, N),
    numlist(1, N, Columns),
    online_domain(Columns, Scale, Domain),
    agent_in_domain(Scale, Model, E, Cost, Conf, Goal, Domain, Agent).

%!  agent_in_domain(+Scale, +Model, +E, +Cost, +Conf, +Goal, +Domain, -Agent) is det.
%
%   The robot before its first observation, in an online_domain/3 made
%   by the caller (one domain serves many runs), with the noise E and
%   the confidence Conf already checked exact rationals
%   (qgolog_qbelief_noise:noise_value/2, confidence_value/2,
%   model_confidence/3).

agent_in_domain(Scale, Model, E, Cost, Conf, Goal, Domain, Agent) :-
    length(Goal, N),
    length(Beliefs, N),
    maplist(=(unknown), Beliefs),
    initial_state(Domain, State),
    Agent = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, []).

%!  model_confidence(+Model, +Confidence, -Conf) is det.
%
%   The confidence the robot acts on: Confidence under the probability
%   model; 1 under the interval model, which keeps no odds (its degrees
%   count possible counts), so it acts on certainty.

model_confidence(interval, _, 1).
model_confidence(probability, Conf, Conf).

%!  confidence_value(+Confidence, -Conf) is det.
%
%   Conf is Confidence as an exact rational (floats via rationalize/1).
%
%   @error qgolog(bad_confidence(Confidence)) unless 0 < Confidence =< 1.

confidence_value(Confidence, Conf) :-
    (   number(Confidence),
        (   float(Confidence)
        ->  Conf0 is rationalize(Confidence)
        ;   Conf0 = Confidence
        ),
        Conf0 > 0,
        Conf0 =< 1
    ->  Conf = Conf0
    ;   throw(error(qgolog(bad_confidence(Confidence)), _))
    ).

goal_check(Scale, Q) :-
    quality_bounds(Scale, Q, _, _).

%!  agent_beliefs(+Agent, -Beliefs:list) is det.
%
%   The belief about each column (`unknown` before it is seen).

agent_beliefs(agent(_, _, _, _, _, _, Beliefs, _, _), Beliefs).

%!  online_domain(+Columns:list(integer), +Scale, -Domain) is det.
%
%   The golog domain of the online robot: `move(X,Y)` for distinct
%   columns, the sensing action `observe(X)` with `senses(observe(X),
%   seen(X))`, the fluent `seen(X)` (initially `unknown`).  The caller
%   unloads it with qgolog_golog_domain:domain_unload/1.

online_domain(Columns, _Scale, Domain) :-
    must_be(list(integer), Columns),
    findall(col(C), member(C, Columns), Cols),
    (   Columns = [_, _|_]
    ->  Moves = [ (prim_action(move(X1, Y1)) :- col(X1), col(Y1), X1 \== Y1),
                  poss(move(X4, Y4), neg(X4 = Y4)),
                  causal_val(move(X7, _), seen(X7), unknown, true),
                  causal_val(move(_, Y7), seen(Y7), unknown, true)
                ]
    ;   Moves = []              % one column: nothing to move
    ),
    append([ Cols,
             [ (prim_action(observe(X2)) :- col(X2)),
               (prim_fluent(seen(X3)) :- col(X3)),
               poss(observe(_), true),
               senses(observe(X5), seen(X5)),
               (initially(seen(X6), unknown) :- col(X6))
             ],
             Moves
           ],
           Clauses),
    domain_from_clauses(online_blocks, Clauses, Domain).

%!  goal_mass(+Scale, +Goal:atom, +Dist:list, -Mass) is det.
%
%   Mass is the probability that a column whose count has distribution
%   Dist lies in the interval of the quality Goal.
goal_mass(Scale, Goal, Dist, Mass) :-
    quality_bounds(Scale, Goal, GL, GH),
    distribution_mass_between(Dist, GL, GH, Mass).

%!  model_dist(+Model, +Belief, -Dist) is det.
%
%   The count distribution of a belief: uniform over the interval of an
%   `interval` belief, the distribution of a `probability` one.

model_dist(interval, iv(L, H, _), D) :-
    uniform_distribution(L, H, D).
model_dist(probability, pd(D, _), D).

%!  observation_outcomes(+Agent, +Column, -Outcomes:list) is det.
%
%   The outcomes of observing Column: `P-Belief` for every quality seen
%   with positive probability P (in scale order), Belief the posterior.
observation_outcomes(Agent, Column, Outcomes) :-
    Agent = agent(Scale, Model, E, _, _, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    model_dist(Model, B, Dist),
    seen_masses(Scale, E, Dist, Masses),
    scale_quality_names(Scale, Names),
    findall(PQ-B1,
            ( member(Q, Names),
              memberchk(Q-PQ, Masses),
              model_observe(Model, Scale, Q, E, B, B1)
            ),
            Outcomes).

%   seen_masses(+Scale, +E, +Dist, -Masses): `Quality-P` for every
%   quality seen with positive probability from a column whose count
%   has distribution Dist.
seen_masses(Scale, E, Dist, Masses) :-
    findall(Q-PQ,
            ( member(N-P, Dist),
              seen_distribution(Scale, E, N, Seen),
              member(Q-L, Seen),
              PQ is P * L
            ),
            Terms),
    keysort(Terms, Sorted),
    group_pairs_by_key(Sorted, Groups),
    findall(Q-PQ,
            ( member(Q-Ps, Groups),
              sum_list(Ps, PQ),
              PQ > 0
            ),
            Masses).

%!  agent_after(+Action, +Outcome, +Agent0, -Agent) is det.
%
%   The robot's state after Action gave Outcome (`ok(Result)`; module
%   documentation).
%
%   @error qgolog(inconsistent_observation(Q, B)) or
%   qgolog(inconsistent_outcome(Action, B)) when the outcome is
%   impossible under the belief (a device that contradicts the model).

agent_after(Action, Outcome, Agent0, Agent) :-
    Agent0 = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs0, State0, Intent0),
    beliefs_after(Action, Outcome, Scale, Model, E, Beliefs0, Beliefs),
    State0 = state(Domain, _),
    domain_update(Domain, Action, Outcome, State0, State),
    intent_after(Action, Outcome, Intent0, Intent),
    Agent = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, Intent).

beliefs_after(observe(N), ok(Q), Scale, Model, E, Beliefs0, Beliefs) :-
    nth1(N, Beliefs0, B0),
    (   B0 == unknown
    ->  prior_belief(Model, Scale, B1)
    ;   B1 = B0
    ),
    model_observe(Model, Scale, Q, E, B1, B),
    replace_nth1(N, Beliefs0, B, Beliefs).
beliefs_after(move(F, T), ok(Moved), Scale, Model, _, Beliefs0, Beliefs) :-
    nth1(F, Beliefs0, BF0),
    (   Moved == true
    ->  scale_top_count(Scale, Top),
        Max is max(Top, 1) + 1000000,
        restrict(Model, Scale, move(F, T), 1, Max, BF0, BF1),
        model_take(Model, Scale, BF1, BF),
        replace_nth1(F, Beliefs0, BF, Beliefs1),
        nth1(T, Beliefs1, BT0),
        model_put(Model, Scale, BT0, BT),
        replace_nth1(T, Beliefs1, BT, Beliefs)
    ;   restrict(Model, Scale, move(F, T), 0, 0, BF0, BF),
        replace_nth1(F, Beliefs0, BF, Beliefs)
    ).

%   A probe goes on while its moves succeed and it is followed; the mark
%   `gambled` at the end stays.
intent_after(Action, Outcome, Intent0, Intent) :-
    (   append(Actions0, [gambled], Intent0)
    ->  Mark = [gambled]
    ;   Actions0 = Intent0,
        Mark = []
    ),
    intent_actions_after(Action, Outcome, Actions0, Actions),
    append(Actions, Mark, Intent).

intent_actions_after(move(F, T), ok(true), [move(F, T)|Intent], Intent) :-
    !.
intent_actions_after(observe(C), ok(_), [observe(C)|Intent], Intent) :-
    !.
intent_actions_after(observe(C), ok(_), [settle(C, Looks0)|Intent0], Intent) :-
    !,
    Looks is Looks0 - 1,
    (   Looks > 0
    ->  Intent = [settle(C, Looks)|Intent0]
    ;   Intent = Intent0
    ).
intent_actions_after(_, _, _, []).

%   The belief of a column about which nothing is known: every count of
%   the scale equally possible.
prior_belief(interval, Scale, iv(0, Top, Q0)) :-
    scale_top_count(Scale, Top),
    scale_quality_names(Scale, [Q0|_]).
prior_belief(probability, Scale, pd(Dist, Q0)) :-
    scale_top_count(Scale, Top),
    scale_quality_names(Scale, [Q0|_]),
    uniform_distribution(0, Top, Dist).

%   restrict(+Model, +Scale, +Why, +Low, +High, +B0, -B): condition the
%   belief on the count lying in Low..High.
restrict(interval, Scale, Why, Low, High, B0, B) :-
    B0 = iv(L0, H0, M0),
    L is max(L0, Low),
    H is min(H0, High),
    (   L =< H
    ->  interval_degrees(Scale, iv(L, H, M0), Pairs),
        degrees_main(Pairs, M0, M),
        B = iv(L, H, M)
    ;   throw(error(qgolog(inconsistent_outcome(Why, B0)), _))
    ).
restrict(probability, Scale, Why, Low, High, B0, B) :-
    B0 = pd(D0, M0),
    include(count_between(Low, High), D0, D1),
    pairs_values(D1, Ps),
    sum_list(Ps, Z),
    (   Z > 0
    ->  maplist(normalised(Z), D1, D),
        probability_degrees(Scale, pd(D, M0), Pairs),
        degrees_main(Pairs, M0, M),
        B = pd(D, M)
    ;   throw(error(qgolog(inconsistent_outcome(Why, B0)), _))
    ).

count_between(Low, High, N-_) :-
    N >= Low,
    N =< High.

normalised(Z, N-P, N-Q) :-
    Q is P rdiv Z.

%!  replace_nth1(+I, +List0, +X, -List) is det.
%
%   List is List0 with its I-th element (from 1) replaced by X.

replace_nth1(I, List0, X, List) :-
    nth1(I, List0, _, Rest),
    nth1(I, List, X, Rest).

prolog:message(error(qgolog(online_model(Model)), _)) -->
    [ 'The online robot needs an exact belief model, interval or probability (got ~q).'-[Model] ].
prolog:message(error(qgolog(bad_confidence(C)), _)) -->
    [ 'Bad confidence ~q: it must be a number above 0 and at most 1.'-[C] ].
prolog:message(error(qgolog(bad_observe_cost(Cost)), _)) -->
    [ 'Bad observation cost ~q: it must be a number at least 0.'-[Cost] ].
prolog:message(error(qgolog(inconsistent_outcome(Action, Belief)), _)) -->
    [ 'The outcome of ~q is impossible under the belief ~q.'-[Action, Belief] ].
