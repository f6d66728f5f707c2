:- module(qgolog_blocks_online_agent,
          [ online_agent/6,             % +Scale, +Model, +Noise, +Cost, +Goal, -Agent
            online_agent/7,             % +Scale, +Model, +Noise, +Cost, +Confidence, +Goal, -Agent
            agent_in_domain/8,          % +Scale, +Model, +E, +Cost, +Conf, +Goal, +Domain, -Agent
            confidence_value/2,         % +Confidence, -Conf
            model_confidence/3,         % +Model, +Confidence, -Conf
            model_dist/3,               % +Model, +Belief, -Dist
            achievable_mass/4,          % +Scale, +Goal, +Dists, -Mass
            agent_decision/2,           % +Agent, -Decision
            agent_after/4,              % +Action, +Outcome, +Agent0, -Agent
            agent_beliefs/2,            % +Agent, -Beliefs
            observation_gain/4,         % +Agent, +Column, -Gain, -PNow
            online_domain/3             % +Columns, +Scale, -Domain
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot's policy: what to do next

The policy of qgolog_blocks_online (agent_decision/2), documented rule
by rule in docs/ONLINE.md and in qgolog_blocks_online's module comment.
The agent's state and its updates are qgolog_blocks_online_belief's
(re-exported here); the probes without noise (rule 9) are
qgolog_blocks_online_learn's, those under noise
qgolog_blocks_online_probe's; both look ahead on the views of
qgolog_blocks_online_view.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(ordsets)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/qbelief/interval)).
:- use_module(library(qgolog/qbelief/probability)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/blocks/robust)).
:- reexport(library(qgolog/blocks/online_belief),
            [ online_agent/6, online_agent/7, agent_in_domain/8,
              confidence_value/2, model_confidence/3, model_dist/3,
              agent_after/4, agent_beliefs/2, online_domain/3
            ]).
:- use_module(library(qgolog/blocks/online_belief),
            [ goal_mass/4, observation_outcomes/3, replace_nth1/4 ]).
:- use_module(library(qgolog/blocks/online_view)).
:- use_module(library(qgolog/blocks/online_learn), [ learning_decision/2 ]).
:- use_module(library(qgolog/blocks/online_probe),
            [ noisy_probe/2, noisy_probe/3, top_overflow_mass/3 ]).

%!  agent_decision(+Agent, -Decision) is det.
%
%   The policy (module documentation): `do(Action)` or `stop(Reason)`,
%   Reason one of `goal`, `unreachable`, `uncertain`.

agent_decision(Agent, Decision) :-
    Agent = agent(Scale, Model, _, _, _, Goal, Beliefs, _, _),
    (   nth1(I, Beliefs, unknown)
    ->  Decision = do(observe(I))
    ;   maplist(model_dist(Model), Beliefs, Dists),
        maplist(goal_mass(Scale), Goal, Dists, Masses),
        known_decision(Agent, Dists, Masses, Decision)
    ).

known_decision(Agent, Dists, Masses, Decision) :-
    Agent = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, Intent),
    (   Intent = [settle(C, _)|Rest],
        \+ unsettled_column(Agent, C)
    ->  Agent1 = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, Rest),
        known_decision(Agent1, Dists, Masses, Decision1),
        revised_decision(Decision1, Agent1, Decision)
    ;   known_decision_(Agent, Dists, Masses, Decision)
    ).

%   revised_decision(+Decision0, +Agent, -Decision): Decision0 made by
%   Agent, which revised the agent's state.
revised_decision(do(Action), Agent, do(Action, Agent)).
revised_decision(do(Action, Agent), _, do(Action, Agent)).
revised_decision(stop(Reason), _, stop(Reason)).

known_decision_(Agent, Dists, Masses, Decision) :-
    Agent = agent(Scale, _, _, _, Conf, Goal, _, _, Intent),
    (   forall(member(M, Masses), M >= Conf)
    ->  Decision = stop(goal)
    ;   achievable_mass(Scale, Goal, Dists, A),
        A =< 1 - Conf
    ->  Decision = stop(unreachable)
    ;   robust_plan_distributions(Scale, Dists, Goal, R),
        (   R.p_success =:= 0
        ->  Decision = stop(unreachable)
        ;   R.guaranteed == true
        ->  R.plan = [Move|_],
            Decision = do(Move)
        ;   Intent = [Next|_],
            Next \== gambled
        ->  (   Next = settle(C, _)
            ->  Decision = do(observe(C))
            ;   Decision = do(Next)
            )
        ;   achievable_mass(Scale, Goal, Dists, A),
            A < 1r2,
            achievability_observation(Agent, Dists, A, Column)
        ->  Decision = do(observe(Column))
        ;   acting_plan(Agent, Dists, R, Plan),
            acting_decision(Agent, Masses, R, Plan, Decision)
        )
    ).

%   acting_decision(+Agent, +Masses, +R, +Plan, -Decision): rules 6-12
%   of the policy, Plan the plan the robot acts on (acting_plan/4).
acting_decision(Agent, Masses, R, Plan, Decision) :-
    Agent = agent(_, _, E, Cost, Conf, Goal, _, _, _),
    (   Plan = [move(F, T)|_],
        (   risky_look(Agent, T)
        ->  Column = T
        ;   E > 0,
            member(Column, [T, F]),
            unsettled_column(Agent, Column)
        ->  true
        )
    ->  Decision = do(observe(Column))
    ;   best_observation(Agent, R.p_success, Gain, Column),
        Gain > Cost
    ->  Decision = do(observe(Column))
    ;   Plan = [Move|_]
    ->  (   E =:= 0,
            Move = move(_, T),
            may_pass_top(Agent, T),
            learning_decision(Agent, Learn)
        ->  Decision = Learn
        ;   E > 0,
            Move = move(_, T),
            top_overflow_mass(Agent, T, Over),
            Over > 1 - Conf,
            noisy_probe(Agent, [T], Probe)
        ->  probe_decision(Agent, Probe, Decision)
        ;   Decision = do(Move)
        )
    ;   confidence_observation(Agent, Masses, Column)
    ->  Decision = do(observe(Column))
    ;   E =:= 0,
        learning_decision(Agent, Learn)
    ->  Decision = Learn
    ;   informative_column(Agent, Column)
    ->  Decision = do(observe(Column))
    ;   E > 0,
        noisy_probe(Agent, Probe)
    ->  probe_decision(Agent, Probe, Decision)
    ;   R.plan = [Move|_]
    ->  Agent = agent(S, M, E, Cost, Conf, Goal, Bs, St, _),
        Decision = do(Move, agent(S, M, E, Cost, Conf, Goal, Bs, St, [gambled]))
    ;   Decision = stop(uncertain)
    ).

%   probe_decision(+Agent, +Actions, -Decision): commit to the actions of
%   a probe and do the first (a mark `gambled` stays).
probe_decision(Agent, [First|Actions], do(First, Agent1)) :-
    Agent = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, Intent),
    (   memberchk(gambled, Intent)
    ->  append([First|Actions], [gambled], Intent1)
    ;   Intent1 = [First|Actions]
    ),
    Agent1 = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, Intent1).

%   acting_plan(+Agent, +Dists, +R, -Plan): the plan the robot acts on:
%   the careful plan, or after its last gamble (rule 12) the robust plan
%   R, so that it does not undo the gamble.
acting_plan(Agent, Dists, R, Plan) :-
    Agent = agent(Scale, _, _, _, _, Goal, _, _, Intent),
    (   memberchk(gambled, Intent)
    ->  Plan = R.plan
    ;   careful_plan(Scale, Dists, Goal, R, Plan)
    ).

%   may_pass_top(+Agent, +T): a block put on T may take it above the top
%   of the scale, where the sensor cannot tell its count.
may_pass_top(Agent, T) :-
    Agent = agent(Scale, Model, _, _, _, _, Beliefs, _, _),
    scale_top_count(Scale, Top),
    nth1(T, Beliefs, BT),
    model_dist(Model, BT, DT),
    last(DT, High-_),
    High >= Top.

%   careful_plan(+Scale, +Dists, +Goal, +R, -Plan): the plan the robot
%   acts on: the robust plan penalised for ending a column above the top
%   of the scale (saturation_weight/1), where its sensor could no longer
%   tell the count, or R's plan when every penalised plan has
%   probability 0.
careful_plan(Scale, Dists, Goal, R, Plan) :-
    saturation_weight(W),
    robust_plan_distributions(Scale, Dists, Goal, [saturation_penalty(W)], RP),
    (   RP.p_success > 0
    ->  Plan = RP.plan
    ;   Plan = R.plan
    ).

%   How much worse than a miss the robot counts a column ending above the
%   top of the scale.
saturation_weight(1).

%!  achievable_mass(+Scale, +Goal:list(atom), +Dists:list, -Mass) is det.
%
%   Mass is the probability, under the column distributions Dists, that
%   the goal is achievable by a redistribution of the blocks: that the
%   total count lies between the sums of the goal intervals' lows and
%   highs (blocks are conserved).

achievable_mass(Scale, Goal, Dists, Mass) :-
    foldl(goal_range(Scale), Goal, 0-0, Low-High),
    foldl(convolve, Dists, [0-1], Total),
    distribution_mass_between(Total, Low, High, Mass).

goal_range(Scale, G, L0-H0, L-H) :-
    quality_bounds(Scale, G, GL, GH),
    L is L0 + GL,
    H is H0 + GH.

%   convolve(+Dist, +Total0, -Total): the distribution of the sum.
convolve(Dist, Total0, Total) :-
    findall(S-P,
            ( member(N-P1, Dist),
              member(T-P2, Total0),
              S is N + T,
              P is P1 * P2
            ),
            Pairs0),
    keysort(Pairs0, Pairs1),
    group_pairs_by_key(Pairs1, Groups),
    maplist(sum_group, Groups, Total).

sum_group(S-Ps, S-P) :-
    sum_list(Ps, P).

%   achievability_observation(+Agent, +Dists, +A, -Column): the column
%   whose observation changes the probability A that the goal is
%   achievable the most in expectation, if that change exceeds the cost
%   of an observation.
achievability_observation(Agent, Dists, A, Column) :-
    Agent = agent(Scale, Model, _, Cost, _, Goal, _, _, _),
    length(Dists, N),
    findall(Change-C,
            ( between(1, N, C),
              observation_outcomes(Agent, C, Outcomes),
              foldl(achievability_change(Scale, Model, Goal, Dists, C, A),
                    Outcomes, 0, Change),
              Change > Cost
            ),
            Pairs),
    Pairs = [P0|Rest],
    foldl(better_gain, Rest, P0, _-Column).

achievability_change(Scale, Model, Goal, Dists, C, A, PQ-B, S0, S) :-
    model_dist(Model, B, D),
    replace_nth1(C, Dists, D, Dists1),
    achievable_mass(Scale, Goal, Dists1, A1),
    S is S0 + PQ * abs(A1 - A).

%   risky_look(+Agent, +T): the move to T may take T above the top of
%   the scale, where the sensor cannot tell counts apart (a count there
%   is seen as the top quality however often it is looked at), and T
%   has changed since it was last seen and looking can tell something:
%   look first.
risky_look(Agent, T) :-
    Agent = agent(_, _, _, _, _, _, _, State, _),
    state_value(State, seen(T), unknown),
    may_pass_top(Agent, T),
    telling_observation(Agent, T).

%   unsettled_column(+Agent, +Column): the robot is not confident of the
%   quality of Column (its likeliest quality has probability below the
%   confidence) and repeated observations can make it so
%   (observable_confidence/5).  Under noise the robot looks at the two
%   columns of a move before it touches them.
unsettled_column(Agent, Column) :-
    Agent = agent(Scale, Model, E, _, Conf, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    model_dist(Model, B, Dist),
    scale_quality_names(Scale, Names),
    findall(P-Q, ( member(Q, Names), goal_mass(Scale, Q, Dist, P) ), Ps),
    max_member(PMax-QMax, Ps),
    PMax < Conf,
    observable_confidence(Scale, E, QMax, Dist, Conf).

%   telling_observation(+Agent, +Column): observing Column changes its
%   distribution by more than 1 - Confidence in expectation (total
%   variation distance).
telling_observation(Agent, Column) :-
    Agent = agent(_, Model, _, _, Conf, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    model_dist(Model, B, D0),
    observation_outcomes(Agent, Column, Outcomes),
    foldl(variation_term(Model, D0), Outcomes, 0, Change),
    Change > 1 - Conf.

variation_term(Model, D0, PQ-B1, S0, S) :-
    model_dist(Model, B1, D1),
    variation(D0, D1, V),
    S is S0 + PQ * V.

%   variation(+D1, +D2, -V): total variation distance of two distributions.
variation(D1, D2, V) :-
    findall(N, ( member(N-_, D1) ; member(N-_, D2) ), Ns0),
    sort(Ns0, Ns),
    foldl(variation_count(D1, D2), Ns, 0, S),
    V is S / 2.

variation_count(D1, D2, N, S0, S) :-
    (   memberchk(N-P1, D1) -> true ; P1 = 0 ),
    (   memberchk(N-P2, D2) -> true ; P2 = 0 ),
    S is S0 + abs(P1 - P2).

%   confidence_observation(+Agent, +Masses, -Column): the column least
%   likely in its goal, among those below the confidence that repeated
%   observations can bring to it (rule 7 of the policy); the lowest
%   column among equals.  Under the interval model, which keeps no odds,
%   only a column not observed since it last changed.
confidence_observation(Agent, Masses, Column) :-
    Agent = agent(Scale, Model, E, _, Conf, Goal, Beliefs, State, _),
    findall(M-C,
            ( nth1(C, Masses, M),
              M < Conf,
              M > 1 - Conf,
              (   Model == interval
              ->  state_value(State, seen(C), unknown)
              ;   true
              ),
              nth1(C, Goal, G),
              nth1(C, Beliefs, B),
              model_dist(Model, B, Dist),
              observable_confidence(Scale, E, G, Dist, Conf)
            ),
            Pairs0),
    sort(Pairs0, [_-Column|_]).

%   observable_confidence(+Scale, +E, +Goal, +Dist, +Conf): observations
%   can tell some count outside the goal from the goal's counts, and
%   repeated ones can bring the goal's probability to Conf: the counts
%   outside the goal that look exactly like a count inside it (the same
%   distribution of qualities seen, e.g. above the top of the scale and
%   at its top) weigh little enough.
observable_confidence(Scale, E, Goal, Dist, Conf) :-
    quality_bounds(Scale, Goal, GL, GH),
    partition({GL, GH}/[N-_]>>( N >= GL, N =< GH ), Dist, In, Out),
    In \== [],
    Out \== [],
    maplist(seen_signature(Scale, E), In, InSigs),
    sort(InSigs, InSet),
    partition({Scale, E, InSet}/[X]>>( seen_signature(Scale, E, X, S), ord_memberchk(S, InSet) ),
              Out, Alike, Telling),
    Telling \== [],
    pairs_values(In, PIn),
    sum_list(PIn, MIn),
    pairs_values(Alike, PAlike),
    sum_list(PAlike, MAlike),
    MIn / (MIn + MAlike) >= Conf.

seen_signature(Scale, E, N-_, Sig) :-
    seen_distribution(Scale, E, N, Sig).

best_observation(Agent, PNow, Gain, Column) :-
    agent_view(Agent, View),
    view_dists(View, Dists),
    length(Dists, N),
    findall(G-C,
            ( between(1, N, C),
              view_gain(View, PNow, C, G)
            ),
            Pairs),
    best_gain(Pairs, Gain, Column).

%   The largest gain, the lowest column among equal gains.
best_gain([G0-C0|Pairs], Gain, Column) :-
    foldl(better_gain, Pairs, G0-C0, Gain-Column).

better_gain(G-C, G0-C0, B) :-
    (   G > G0
    ->  B = G-C
    ;   B = G0-C0
    ).

%!  observation_gain(+Agent, +Column, -Gain, -PNow) is det.
%
%   PNow is the success probability of the best plan now; Gain the
%   expected success probability of the best plan after observing Column,
%   minus PNow.

observation_gain(Agent, Column, Gain, PNow) :-
    agent_view(Agent, View),
    view_success(View, PNow),
    view_gain(View, PNow, Column, Gain).

informative_column(Agent, Column) :-
    Agent = agent(_, Model, _, _, _, _, Beliefs, State, _),
    nth1(Column, Beliefs, B),
    state_value(State, seen(Column), unknown),
    observation_outcomes(Agent, Column, Outcomes),
    model_dist(Model, B, Dist),
    member(_-B1, Outcomes),
    model_dist(Model, B1, Dist1),
    \+ same_support(Dist, Dist1),
    !.

same_support(D1, D2) :-
    pairs_keys(D1, K),
    pairs_keys(D2, K).
