:- module(qgolog_blocks_online_learn,
          [ learning_decision/2         % +Agent, -Decision
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot without noise: learning by a look or a probe

Rule 9 of the policy of qgolog_blocks_online_agent (docs/ONLINE.md):
without noise, when no move is safe and no observation is worth its
cost, the robot settles the question, whether the best plan is
guaranteed or the goal unreachable, by the observation most likely to
settle it, or else by a *probe*: k equal moves from a column F to a
column T and then a look at F or T, which brings a column above the top
of the scale, where the sensor cannot tell counts apart, back into
view.  Failing that, it probes for the largest expected gain of the
success probability (Kind `gain`).

Probes are valued looking ahead on views (qgolog_blocks_online_view):
one walk along a probe's successful moves values every length at once
(probe_step/3), and whether an observation settles the question is
decided from the columns' supports without the robust planner's search
(settled_question/1).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/blocks/online_belief), [ model_dist/3 ]).
:- use_module(library(qgolog/blocks/online_view)).

%!  learning_decision(+Agent, -Decision) is semidet.
%
%   Without noise, settle the question by an observation or a probe
%   (rule 9 of the policy): Decision is `do(observe(C))`, or the first
%   action of a probe with the agent committed to the rest (its intent).
%   Fails if no observation or probe settles it or gains enough.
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
    view_empty(A, F, P0, P1),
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
    foldl(better_probe, Pairs, P0-C0, _-Column).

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
