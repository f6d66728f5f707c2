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

/** <module> The online robot's policy: what to do next

The policy of qgolog_blocks_online (agent_decision/2), documented rule
by rule in docs/ONLINE.md and in qgolog_blocks_online's module comment.
The agent's state and its updates are qgolog_blocks_online_belief's
(re-exported here); the probes under noise are
qgolog_blocks_online_probe's.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(yall)).
:- use_module(library(ordsets)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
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

%   learning_decision(+Agent, -Decision): without noise, settle the
%   question by an observation or a probe (rule 9 of the policy).
learning_decision(Agent, Decision) :-
    Agent = agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, _),
    (   settling_observation(Agent, Column)
    ->  Decision = do(observe(Column))
    ;   (   best_probe(Agent, settle, [Probe|Probes])
        ->  true
        ;   best_probe(Agent, gain, [Probe|Probes])
        )
    ->  Decision = do(Probe, agent(Scale, Model, E, Cost, Conf, Goal, Beliefs, State, [Probe|Probes]))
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
              gain_(View, PNow, C, G)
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
    gain_(View, PNow, Column, Gain).

%   gain_(+View, +PNow, +Column, -Gain): as observation_gain/4 on a view
%   (qgolog_blocks_online_view) whose success probability is PNow.
gain_(View, PNow, Column, Gain) :-
    view_outcomes(View, Column, Outcomes),
    outcomes_gain(View, PNow, Column, Outcomes, _, Gain).

%   outcomes_gain(+View, +PNow, +Column, +Outcomes, ?Table, -Gain): as
%   gain_/4, with Table the success table of the columns but Column
%   (others_table/3), made here if unbound and needed: an outcome that
%   changes Column's distribution is valued with it.
outcomes_gain(View, PNow, Column, Outcomes, Table, Gain) :-
    foldl(outcome_value(View, PNow, Column, Table), Outcomes, 0, Expected),
    Gain is Expected - PNow.

outcome_value(View, PNow, Column, Table, PQ-D1, V0, V) :-
    view_dists(View, Dists),
    nth1(Column, Dists, D0),
    (   D0 == D1
    ->  V is V0 + PQ * PNow
    ;   (   var(Table)
        ->  others_table(View, Column, Table)
        ;   true
        ),
        column_success(View, Column, D1, Table, P),
        V is V0 + PQ * P
    ).

%   best_probe(+Agent, -Actions): the shortest probe, k equal moves from
%   F to T (k up to the widest quality interval) followed by an
%   observation of F or T, that settles the question (guaranteed plan or
%   proven unreachable) with positive probability; among probes of one
%   length the most likely to settle it, then the first.  Actions are the
%   moves and the observation.
best_probe(Agent, Actions) :-
    best_probe(Agent, settle, Actions).

%   best_probe(+Agent, +Kind, -Actions): Kind `settle` as best_probe/2;
%   Kind `gain` the shortest probe whose expected success probability of
%   the best plan afterwards exceeds the one now by more than the cost
%   of an observation, relatively (P * (1 + Cost)): in a tight setting,
%   where every column must end at the top of its goal, the chance is
%   small however much is known, but learning one column's count still
%   multiplies it.
best_probe(Agent, Kind, Actions) :-
    Agent = agent(Scale, Model, _, Cost, Conf, _, Beliefs, _, _),
    agent_view(Agent, View),
    length(Beliefs, N),
    findall(W, ( member(q(_, L, H), Scale.qualities), W is H - L + 1 ), Ws),
    max_list(Ws, K),
    (   Kind == settle
    ->  Threshold is 1 - Conf
    ;   view_success(View, PNow),
        Threshold is PNow * (1 + Cost)
    ),
    findall(probe(F, T, Cs, Kind, walk(View, 1, Accs)),
            ( between(1, N, F),
              between(1, N, T),
              F =\= T,
              nth1(F, Beliefs, BF),
              model_take_possible(Model, Scale, BF),
              findall(C, probe_column(Kind, Model, BF, F, T, C), Cs),
              Cs \== [],
              same_length(Cs, Accs),
              maplist(=(0), Accs)
            ),
            Walks),
    probe_search(1, K, Threshold, Walks, Actions).

%   probe_search(+Length, +K, +Threshold, +Walks, -Actions): the probes
%   of Length moves (then of Length + 1, up to K) whose value exceeds
%   Threshold; the best of the shortest.  Walks holds, per (F, T) in
%   order, the probe walked one move shorter (probe_step/3),
%   so each length costs one move per (F, T), not Length.
probe_search(Length, K, Threshold, Walks0, Actions) :-
    Length =< K,
    maplist(probe_step, Walks0, Walks, Valuess),
    findall(V-Probe,
            ( nth1(I, Walks, probe(F, T, Cs, _, _)),
              nth1(I, Valuess, Values),
              nth1(J, Cs, C),
              nth1(J, Values, V),
              V > Threshold,
              length(Ms, Length),
              maplist(=(move(F, T)), Ms),
              append(Ms, [observe(C)], Probe)
            ),
            Pairs),
    (   Pairs = [V0-P0|Rest]
    ->  foldl(better_probe, Rest, V0-P0, _-Actions)
    ;   Length1 is Length + 1,
        probe_search(Length1, K, Threshold, Walks, Actions)
    ).

%   probe_column(+Kind, +Model, +BF, +F, +T, -C): the column a probe
%   looks at: F or T to settle the question; to gain, F itself when its
%   count is uncertain (the probe learns it).
probe_column(settle, _, _, F, T, C) :-
    member(C, [F, T]).
probe_column(gain, Model, BF, F, _, F) :-
    model_dist(Model, BF, [_, _|_]).

better_probe(V-M, V0-M0, B) :-
    (   V > V0
    ->  B = V-M
    ;   B = V0-M0
    ).

%   probe_step(+Probe0, -Probe, -Values): one more move of a probe
%   probe(F, T, Cs, Kind, Walk) from F to T, looking at each column of Cs
%   at its end.  A probe of k moves (each move's outcome seen; a failed
%   move ends the probe) and then an observation of C is worth, for
%   Kind `settle`, the probability that it settles the question, and
%   for Kind `gain` the expected success probability of the best plan
%   afterwards: the sum over its ends, the first
%   failure after i < k successful moves or k successes, of the end's
%   probability times its value (end_value/4).  Walk is walk(A, Ps,
%   Accs): A the view (qgolog_blocks_online_view) after the moves so far
%   all succeeded (`none` once a move is sure to fail), Ps their
%   probability, Accs per column of Cs the part of the value from the
%   failures so far.  Values are exact rationals, so the sum is the one
%   of the nested definition.
probe_step(Probe, Probe, Accs) :-
    Probe = probe(_, _, _, _, walk(none, _, Accs)),
    !.
probe_step(probe(F, T, Cs, Kind, walk(A, Ps, Accs0)),
           probe(F, T, Cs, Kind, walk(A1, Ps1, Accs)), Values) :-
    view_dists(A, Dists),
    nth1(F, Dists, DF),
    (   DF = [0-P0|_]
    ->  true
    ;   P0 = 0
    ),
    P1 is 1 - P0,
    (   P0 > 0
    ->  view_after(move(F, T), ok(false), A, AF),
        maplist(end_value(Kind, AF), Cs, VFs),
        maplist(add_weighted(Ps * P0), Accs0, VFs, Accs)
    ;   Accs = Accs0
    ),
    (   P1 > 0
    ->  view_after(move(F, T), ok(true), A, A1),
        Ps1 is Ps * P1,
        maplist(end_value(Kind, A1), Cs, VTs),
        maplist(add_weighted(Ps1), Accs, VTs, Values)
    ;   A1 = none,
        Ps1 = 0,
        Values = Accs
    ).

add_weighted(W, S0, V, S) :-
    S is S0 + W * V.

%   end_value(+Kind, +View, +Column, -Value): the value of observing
%   Column at the end of a probe (probe_step/3).
end_value(settle, View, Column, Value) :-
    resolution(View, Column, Value).
end_value(gain, View, Column, Value) :-
    view_dists(View, Dists),
    others_table(View, Column, Table),
    nth1(Column, Dists, Dist),
    column_success(View, Column, Dist, Table, P),
    view_outcomes(View, Column, Outcomes),
    outcomes_gain(View, P, Column, Outcomes, Table, Gain),
    Value is P + Gain.

%   settling_observation(+Agent, -Column): the column whose observation
%   settles the question most likely (module documentation, rule 7),
%   if any does with positive probability.
settling_observation(Agent, Column) :-
    Agent = agent(_, _, _, _, Conf, _, Beliefs, _, _),
    agent_view(Agent, View),
    length(Beliefs, N),
    findall(P-C,
            ( between(1, N, C),
              resolution(View, C, P),
              P > 1 - Conf
            ),
            [P0-C0|Pairs]),
    foldl(better_gain, Pairs, P0-C0, _-Column).

%   resolution(+View, +Column, -P): the probability that observing
%   Column settles the question: afterwards the best plan is guaranteed
%   or the goal is proven unreachable.
resolution(View, Column, P) :-
    view_dists(View, Dists),
    view_goal_bounds(View, Bounds),
    nth1(Column, Dists, _, Others),
    nth1(Column, Bounds, Bound, OtherBounds),
    maplist(dist_support, Others, Supports),
    foldl(support_sums, Supports, OtherBounds, sums(true, 0, 0, 0, 0, 0, 0), Sums),
    view_supports(View, Column, Outcomes),
    foldl(settled_mass(Sums, Bound), Outcomes, 0, P).

dist_support(Dist, Low-High) :-
    Dist = [Low-_|_],
    last(Dist, High-_).

%   settled_mass(+Sums, +Bound, +Outcome, +P0, -P): add the outcome's
%   probability if it settles the question (settled_question/2), Sums
%   those of the other columns and Bound the observed column's goal.
settled_mass(Sums0, Bound, PQ-Support, P0, P) :-
    support_sums(Support, Bound, Sums0, Sums),
    (   settled_question(Sums)
    ->  P is P0 + PQ
    ;   P = P0
    ).

%   support_sums(+Support, +Bound, +Sums0, -Sums): add a column with
%   support L..H (the counts its distribution allows) and goal GL..GH to
%   sums(Fit, DLow, DHigh, L, H, GL, GH): Fit whether every column's
%   range of fitting changes GL - L .. GH - H is non-empty, DLow and
%   DHigh the sums of those ranges' ends, L and H of the supports' ends,
%   GL and GH of the goals' ends.
support_sums(L-H, GL-GH, sums(Fit0, DL0, DH0, L0, H0, GL0, GH0),
             sums(Fit, DL, DH, L1, H1, GL1, GH1)) :-
    DLow is GL - L,
    DHigh is GH - H,
    (   Fit0 == true,
        DLow =< DHigh
    ->  Fit = true
    ;   Fit = false
    ),
    DL is DL0 + DLow,
    DH is DH0 + DHigh,
    L1 is L0 + L,
    H1 is H0 + H,
    GL1 is GL0 + GL,
    GH1 is GH0 + GH.

%   settled_question(+Sums): the best plan is guaranteed or the goal is
%   unachievable, i.e. the robust planner's success probability is 1 or
%   0, decided from the columns' supports (support_sums/4) without its
%   search.  It is 0 iff no total the supports allow (an interval of
%   totals, L..H) is in the goal's range of totals GL..GH
%   (achievable_mass/4).  It is 1 iff there are net changes d_i summing
%   to 0 that put every column's whole support [L_i, H_i] in its goal
%   [GL_i, GH_i]: d_i in [GL_i - L_i, GH_i - H_i], so iff every such
%   range is non-empty and the sums of their ends enclose 0.
settled_question(sums(Fit, DLow, DHigh, L, H, GL, GH)) :-
    (   Fit == true,
        DLow =< 0,
        DHigh >= 0
    ->  true
    ;   H < GL
    ->  true
    ;   L > GH
    ).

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
