:- module(qgolog_blocks_online_probe,
          [ noisy_probe/2,              % +Agent, -Actions
            noisy_probe/3,              % +Agent, +Columns, -Actions
            probe_candidate/2,          % +Agent, ?Column
            top_overflow_mass/3,        % +Agent, +Column, -Mass
            quality_outcomes/3          % +Agent, +Column, -Outcomes
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The online robot's probes under noise

Under noise the sensor cannot tell apart two counts that it sees the
same way: every count above the top of the scale and the top count
itself (all are seen as the top quality, always), or two inner counts
of one quality.  Looking again does not help; moving blocks does.  A
*probe* moves k blocks from a column F to a column T, which brings F's
counts in question down to a border of the scale's qualities, where
the sensor tells them apart, and then looks at F until the robot is
sure of F's quality (the intent `settle(F, L)` of qgolog_blocks_online_agent):
each look at a border count multiplies the odds by (1 - E) / E.

noisy_probe/2 chooses the probe by the expected success probability of
the best robust plan (qgolog_blocks_robust) after it, counting the
repeated looks as one noiseless look at F (quality_outcomes/3): under
noise, looks repeated until the robot is sure of the quality tell it
the quality, as one look without noise would.  The robot then plans
again; its plan moves the blocks back where they are needed.
docs/ONLINE.md (rules 8 and 12) says when the policy probes.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(yall)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/noise)).
:- use_module(library(qgolog/blocks/robust)).
:- use_module(library(qgolog/blocks/online_belief)).
:- use_module(library(qgolog/blocks/online_view)).

%!  noisy_probe(+Agent, -Actions:list) is semidet.
%
%   The shortest probe under noise: k equal moves from a column F to
%   another column T (k at most the widest quality interval of the
%   scale) followed by `settle(F, L)` (look at F until sure of its
%   quality, at most L times).  After the moves (if they all succeed) F
%   must have two qualities possible, and the expected success
%   probability of the best plan afterwards must exceed the one now, P,
%   relatively by more than the cost of an observation (P * (1 + Cost))
%   and absolutely by more than 1 - confidence.  Among probes of one
%   length the one of largest expected success, then the first.  F is a
%   candidate column (probe_candidate/2).  Fails if there is none.
%
%!  noisy_probe(+Agent, +Columns:list, -Actions:list) is semidet.
%
%   As noisy_probe/2, with F one of Columns that is a candidate.

noisy_probe(Agent, Actions) :-
    Agent = agent(_, _, _, _, _, _, Beliefs, _, _),
    length(Beliefs, N),
    numlist(1, N, Columns),
    noisy_probe(Agent, Columns, Actions).

noisy_probe(Agent, Columns, Actions) :-
    Agent = agent(Scale, _, _, Cost, Conf, _, Beliefs, _, _),
    include(probe_candidate(Agent), Columns, Fs),
    Fs \== [],
    agent_view(Agent, View0),
    view_success(View0, PNow),
    Threshold is max(PNow * (1 + Cost), PNow + 1 - Conf),
    length(Beliefs, N),
    findall(W, ( member(q(_, L, H), Scale.qualities), W is H - L + 1 ), Ws),
    max_list(Ws, K),
    agent_view(Agent, View),
    findall(probe(F, T, Rest, walk(View, 1, 0)),
            ( member(F, Fs),
              between(1, N, T),
              T =\= F,
              rest_table(View, F, T, Rest)
            ),
            Walks),
    probe_search(1, K, Threshold, Walks, Actions).

%   probe_search(+Length, +K, +Threshold, +Walks, -Actions): the probes of
%   Length moves (then of Length + 1, up to K) whose expected success
%   exceeds Threshold; the best of the shortest.  Walks holds, per
%   (F, T) in order, the probe walked one move shorter (probe_step/3).
probe_search(Length, K, Threshold, Walks0, Actions) :-
    Length =< K,
    maplist(probe_step, Walks0, Walks, Values),
    findall(V-Probe,
            ( nth1(I, Walks, probe(F, T, _, _)),
              nth1(I, Values, value(V)),
              V > Threshold,
              length(Ms, Length),
              maplist(=(move(F, T)), Ms),
              settle_looks(Looks),
              append(Ms, [settle(F, Looks)], Probe)
            ),
            Pairs),
    (   Pairs = [V0-P0|Rest]
    ->  foldl(better_value, Rest, V0-P0, _-Actions)
    ;   Length1 is Length + 1,
        probe_search(Length1, K, Threshold, Walks, Actions)
    ).

%   The most looks of a settle intent.
settle_looks(8).

better_value(V-M, V0-M0, B) :-
    (   V > V0
    ->  B = V-M
    ;   B = V0-M0
    ).

%!  probe_candidate(+Agent, ?Column) is nondet.
%
%   Column is worth a probe: it may hold the top count of the scale or
%   more (probability above 1 - confidence), where the sensor sees every
%   count as the top quality and one more block takes it out of view,
%   and it has at least two counts that the sensor sees the same way (so
%   looking cannot tell them apart).

probe_candidate(Agent, Column) :-
    Agent = agent(Scale, Model, E, _, Conf, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    B \== unknown,
    model_dist(Model, B, Dist),
    model_take_possible(Model, Scale, B),
    top_count_mass(Scale, Dist, MTop),
    MTop > 1 - Conf,
    alike_counts(Scale, E, Dist).

%   top_count_mass(+Scale, +Dist, -Mass): the probability of the top
%   count of the scale or more.
top_count_mass(Scale, Dist, Mass) :-
    scale_top_count(Scale, Top),
    foldl({Top}/[N-P, S0, S]>>( N >= Top -> S is S0 + P ; S = S0 ), Dist, 0, Mass).

%!  top_overflow_mass(+Agent, +Column, -Mass) is det.
%
%   Mass is the probability that one more block on Column takes it above
%   the top of the scale (that it holds the top count or more now).

top_overflow_mass(Agent, Column, Mass) :-
    Agent = agent(Scale, Model, _, _, _, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    model_dist(Model, B, Dist),
    top_count_mass(Scale, Dist, Mass).

%   alike_counts(+Scale, +E, +Dist): two counts of Dist are seen alike
%   (the same distribution of qualities).
alike_counts(Scale, E, Dist) :-
    pairs_keys(Dist, Ns),
    maplist({Scale, E}/[N, S]>>seen_distribution(Scale, E, N, S), Ns, Sigs),
    msort(Sigs, Sorted),
    append(_, [S1, S2|_], Sorted),
    S1 == S2,
    !.

%   probe_step(+Probe0, -Probe, -Value): one more move of the probe
%   probe(F, T, Rest, Walk) from F to T, Rest the success table of the
%   columns it leaves alone (rest_table/4).  A probe of k moves (each move's outcome seen; a failed move
%   proves F empty and ends it) and then learning F's quality is worth
%   the expected success probability of the best plan afterwards: the
%   sum over its ends, the first failure after i < k successful moves or
%   k successes, of the end's probability times the success probability
%   then (empty_success/2, learnt_success/5).  It has no value (`none`)
%   when a move before the last cannot succeed, or when after k
%   successes F's quality is already certain.  Walk is walk(A, Ps, Acc): A the
%   view (qgolog_blocks_online_view) after the moves so far all
%   succeeded (`none` once a move cannot), Ps their probability, Acc the
%   part of the value from the failures so far; values are exact
%   rationals.
probe_step(Probe, Probe, none) :-
    Probe = probe(_, _, _, walk(none, _, _)),
    !.
probe_step(probe(F, T, Rest, walk(A, Ps, Acc0)), probe(F, T, Rest, walk(A1, Ps1, Acc)), Value) :-
    view_empty(A, F, P0, P1),
    (   P1 > 0
    ->  (   P0 > 0
        ->  view_after(move(F, T), ok(false), A, AF),
            empty_success(AF, VF),
            Acc is Acc0 + Ps * P0 * VF
        ;   Acc = Acc0
        ),
        view_after(move(F, T), ok(true), A, A1),
        Ps1 is Ps * P1,
        (   learnt_success(A1, F, T, Rest, VT)
        ->  V is Acc + Ps1 * VT,
            Value = value(V)
        ;   Value = none
        )
    ;   A1 = none,
        Ps1 = 0,
        Acc = Acc0,
        Value = none
    ).

%   learnt_success(+View, +F, +T, +Rest, -V): the expected success
%   probability of the best plan after learning F's quality
%   (quality_outcomes/3 on a view), Rest the success table of the
%   columns but F and T (rest_table/4).  Fails if F's quality is
%   already certain.
learnt_success(View, F, T, Rest, V) :-
    view_quality_outcomes(View, F, Outcomes),
    Outcomes = [_, _|_],
    others_table(View, F, T, Rest, Table),
    foldl(outcome_success(View, F, Table), Outcomes, 0, V).

%   empty_success(+View, -V): the success probability of the best plan
%   after a failed move of the probe (its column proven empty).
empty_success(View, V) :-
    view_success(View, V).

outcome_success(View, F, Table, PQ-Dist, V0, V) :-
    column_success(View, F, Dist, Table, P),
    V is V0 + PQ * P.

%!  quality_outcomes(+Agent, +Column, -Outcomes:list) is det.
%
%   What learning Column's quality can give: `P-Belief` for every
%   quality that the column's counts have with positive probability P
%   (counts above the top count as the top quality), Belief the belief
%   conditioned on that quality, as after one look without noise.

quality_outcomes(Agent, Column, Outcomes) :-
    Agent = agent(Scale, Model, _, _, _, _, Beliefs, _, _),
    nth1(Column, Beliefs, B),
    model_dist(Model, B, Dist),
    scale_quality_names(Scale, Names),
    findall(PQ-B1,
            ( member(Q, Names),
              foldl(quality_mass(Scale, Q), Dist, 0, PQ),
              PQ > 0,
              model_observe(Model, Scale, Q, 0, B, B1)
            ),
            Outcomes).

quality_mass(Scale, Q, N-P, S0, S) :-
    (   seen_distribution(Scale, 0, N, [Q-_])
    ->  S is S0 + P
    ;   S = S0
    ).
