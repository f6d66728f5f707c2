:- module(test_online_scale, []).

/*  The online robot at scale (issue 11, items 4 and 5): the confidence
    stopping rule and the default model under noise
    (qgolog_blocks_online), the online experiment over a setting's pairs,
    exact or sampled with confidence intervals
    (qgolog_experiment_online), and `qgolog experiment success --planner
    online`.  Everything here is seeded and takes a few seconds; the
    figures of the full setting are measured by bench/bench_online.pl.
*/

:- use_module(library(plunit)).
:- use_module(cli_capture).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/online)).
:- use_module(library(qgolog/blocks/online_probe)).
:- use_module(library(qgolog/experiments/setting)).
:- use_module(library(qgolog/experiments/online_sample)).

close_to(X, Y) :-
    abs(X - Y) < 1.0e-4.

:- begin_tests(online_confidence).

%   Seen small once with noise 0.1, the count may be 0 or 5 (each
%   1/40): small has probability 38/40 < 0.99, so the robot looks again;
%   seen small twice, 362/364 >= 0.99: it stops at the goal.
test(confidence_stopping_rule) :-
    paper_scale(S),
    online_agent(S, probability, 0.1, 0.05, 0.99, [small], A0),
    agent_after(observe(1), ok(small), A0, A1),
    agent_beliefs(A1, [pd(D1, _)]),
    assertion(D1 == [0-1r40, 1-9r40, 2-1r4, 3-1r4, 4-9r40, 5-1r40]),
    agent_decision(A1, Decision1),
    assertion(Decision1 == do(observe(1))),
    agent_after(observe(1), ok(small), A1, A2),
    agent_beliefs(A2, [pd(D2, _)]),
    assertion(D2 == [0-1r364, 1-81r364, 2-25r91, 3-25r91, 4-81r364, 5-1r364]),
    agent_decision(A2, Decision2),
    assertion(Decision2 == stop(goal)).

test(lower_confidence_stops_sooner) :-
    paper_scale(S),
    online_agent(S, probability, 0.1, 0.05, 0.9, [small], A0),
    agent_after(observe(1), ok(small), A0, A1),
    agent_decision(A1, Decision),
    assertion(Decision == stop(goal)).

%   The interval model keeps no odds: it stops at the goal only when
%   certain, whatever the confidence.
test(interval_model_needs_certainty) :-
    paper_scale(S),
    online_agent(S, interval, 0.1, 0.05, 0.5, [small], A0),
    agent_after(observe(1), ok(small), A0, A1),
    agent_decision(A1, Decision),
    assertion(Decision \== stop(goal)).

%   Confident that the goal is unachievable: the robot stops without
%   moving.
test(confidently_unreachable) :-
    paper_scale(S),
    Req = _{scale:S, goal:[large, large], noise:0.1, observe_cost:0.05,
            max_steps:60, initial:[2, 3], seed:4},
    online_solve(Req, R),
    assertion(R.stopped == unreachable),
    assertion(R.moves == 0).

test(bad_confidence, [error(qgolog(bad_confidence(1.5)))]) :-
    paper_scale(S),
    online_agent(S, probability, 0.1, 0.05, 1.5, [small], _).

test(default_model_follows_noise) :-
    paper_scale(S),
    Base = _{scale:S, goal:[large, zero, small], observe_cost:0.05,
             max_steps:100, initial:[5, 3, 8], seed:3},
    online_solve(Base.put(noise, 0.1), RN),
    assertion(RN.model == probability),
    online_solve(Base.put(noise, 0), R0),
    assertion(R0.model == interval),
    online_solve(Base.put(_{noise:0.1, model:interval}), RI),
    assertion(RI.model == interval).

%   Table 5's scenario with noise 0.1: the probability model reaches the
%   goal, confident, and every column is truly achieved.
test(table5_with_noise_reaches_goal) :-
    paper_scale(S),
    Req = _{scale:S, goal:[large, zero, small, small, large], noise:0.1,
            observe_cost:0.05, max_steps:100, initial:[5, 3, 0, 7, 10],
            seed:1},
    online_solve(Req, R),
    assertion(R.stopped == goal),
    assertion(R.achieved == [true, true, true, true, true]),
    assertion(R.model == probability).

test(cli_default_model_under_noise) :-
    cli_run([online, '--initial', '5,3,8', '--goal', 'L,Z,S', '--noise', '0.1',
             '--format', json], _, Out),
    atom_json_dict(Out, J, []),
    assertion(J.model == "probability").

test(cli_bad_confidence) :-
    cli_run([online, '--initial', '5,3', '--goal', 'L,Z', '--confidence', '0'],
            Status, _, Err),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "confidence")).

:- end_tests(online_confidence).

:- begin_tests(online_experiment).

%   Known values of the 95% Wilson score interval (the last computed
%   independently, in Python, from the textbook formula).
test(wilson_known_values) :-
    wilson_interval(5, 10, L1, H1),
    assertion(close_to(L1, 0.236593)),
    assertion(close_to(H1, 0.763407)),
    wilson_interval(0, 10, L2, H2),
    assertion(L2 =:= 0.0),
    assertion(close_to(H2, 0.277533)),
    wilson_interval(20, 20, L3, H3),
    assertion(close_to(L3, 0.838875)),
    assertion(H3 =:= 1.0),
    wilson_interval(81, 263, L4, H4),
    assertion(close_to(L4, 0.255289)),
    assertion(close_to(H4, 0.366210)).

%   1..5: mean 3, s = sqrt(2.5), 3 +- 1.96 * s / sqrt(5).
test(mean_interval_known_values) :-
    mean_interval(15, 55, 5, L, H),
    assertion(close_to(L, 1.614096)),
    assertion(close_to(H, 4.385904)).

test(full_knowledge_moves) :-
    paper_scale(S),
    full_knowledge_moves(S, [5, 3, 0, 7, 10], [large, zero, small, small, large], M1),
    assertion(M1 == 6),
    full_knowledge_moves(S, [4, 6], [zero, large], M2),
    assertion(M2 == 4),
    full_knowledge_moves(S, [12, 0, 0], [large, small, small], M3),
    assertion(M3 == 2),
    assertion(\+ full_knowledge_moves(S, [1, 1], [large, large], _)).

tiny_setting(Setting) :-
    experiment_setting([columns(2), max(4), width(2), planner(online),
                        jobs(2), seed(5)], Setting).

test(sample_is_uniform_over_pairs) :-
    tiny_setting(S),
    online_pairs(S, [sample(3000)], Pairs),
    length(Pairs, 3000),
    %   25 configurations x 9 goals = 225 pairs, 13.3 draws each.
    findall(C-G, member(pair(_, C, G), Pairs), CGs),
    msort(CGs, Sorted),
    clumped_counts(Sorted, Counts),
    length(Counts, Distinct),
    assertion(Distinct == 225),
    %   Chi-square with 224 degrees of freedom: 99.9% quantile 303.
    Expected is 3000 / 225,
    foldl({Expected}/[K, S0, S1]>>(S1 is S0 + (K - Expected)^2 / Expected),
          Counts, 0, Chi2),
    assertion(Chi2 < 303).

clumped_counts(Sorted, Counts) :-
    clumped_pairs(Sorted, Clumped),
    pairs_values(Clumped, Counts).

clumped_pairs([], []).
clumped_pairs([X|Xs], [X-N|Ps]) :-
    take_same(X, Xs, 1, N, Rest),
    clumped_pairs(Rest, Ps).

take_same(X, [Y|Ys], N0, N, Rest) :-
    X == Y,
    !,
    N1 is N0 + 1,
    take_same(X, Ys, N1, N, Rest).
take_same(_, Rest, N, N, Rest).

figure(Result, Key, F) :-
    qgolog_experiment_online:online_json(Result, J),
    get_dict(Key, J, F).

%   The exact figures of the tiny setting (every pair, no noise) lie in
%   the 95% intervals of a sampled run with a fixed seed.
test(sampled_estimate_covers_exact_figure) :-
    tiny_setting(S),
    online_experiment(S, [], Exact),
    assertion(Exact.pairs == 225),
    assertion(Exact.random == false),
    online_experiment(S, [sample(400)], Sampled),
    assertion(Sampled.pairs == 400),
    assertion(Sampled.random == true),
    forall(member(K, [all, bound, achieved_given_achievable]),
           ( figure(Exact, K, FE),
             figure(Sampled, K, FS),
             FS.ci = [Lo, Hi],
             assertion(FE.ci == [FE.value, FE.value]),
             assertion(Lo =< FE.value),
             assertion(FE.value =< Hi)
           )),
    figure(Exact, achieved_given_achievable, G),
    assertion(G.value =:= 1.0),
    figure(Exact, bound, B),
    %   71 of the 225 pairs are achievable (counted independently).
    assertion(B.count == 71).

test(same_result_whatever_the_jobs) :-
    tiny_setting(S1),
    online_experiment(S1, [sample(60), noise(0.1)], R1),
    S2 = S1.put(jobs, 1),
    online_experiment(S2, [sample(60), noise(0.1)], R2),
    assertion(R1.acc == R2.acc),
    assertion(R1.model == probability).

test(too_many_pairs_without_sample,
     [error(qgolog(online_too_many(380204032, 20000)))]) :-
    experiment_setting([planner(online)], S),
    online_experiment(S, [], _).

test(cli_json_achieved_given_achievable) :-
    cli_run([experiment, success, '--planner', online, '--columns', '2',
             '--max', '4', '--width', '2', '--sample', '80', '--seed', '3',
             '--format', json, '--no-progress'], Status, Out),
    assertion(Status == 0),
    atom_json_dict(Out, J, []),
    G = J.achieved_given_achievable,
    G.ci = [Lo, Hi],
    assertion(Lo =< G.value),
    assertion(G.value =< Hi),
    assertion(G.of == J.bound.count),
    assertion(J.pairs == 80),
    assertion(J.sampled == true),
    assertion(is_dict(J.full_knowledge_moves)),
    assertion(is_dict(J.mean_observations)).

test(cli_full_setting_needs_sample) :-
    cli_run([experiment, success, '--planner', online, '--no-progress'],
            Status, _, Err),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "--sample N")).

test(cli_online_flag_needs_online_planner) :-
    cli_run([experiment, success, '--columns', '2', '--max', '4', '--width', '2',
             '--noise', '0.1', '--no-progress'], Status, _, Err),
    assertion(Status == 2),
    assertion(sub_string(Err, _, _, _, "--planner online")).

:- end_tests(online_experiment).

:- begin_tests(online_noise_rules).

width2(S) :-
    width_scale(2, [zero, small, large], S).

%   The width-2 scale (zero 0, small 1-2, large 3-4), noise 0.1, goal
%   large, zero, small: column 1 seen large (2, 3 or 4 blocks), column
%   2 seen small, column 3 seen small, then a block moved from column 2
%   to column 1, which now holds 3, 4 or 5 blocks: 5 is above the top,
%   and the sensor sees 4 and 5 alike (large, always).
above_top_agent(A) :-
    width2(S),
    online_agent(S, probability, 0.1, 0.05, 0.99, [large, zero, small], A0),
    foldl([Act-O, X0, X]>>agent_after(Act, ok(O), X0, X),
          [observe(1)-large, observe(2)-small, observe(3)-small, move(2, 1)-true],
          A0, A).

test(above_top_beliefs) :-
    above_top_agent(A),
    agent_beliefs(A, [pd(D1, _), pd(D2, _), pd(D3, _)]),
    assertion(D1 == [3-1r20, 4-9r20, 5-1r2]),
    assertion(D2 == [0-9r19, 1-9r19, 2-1r19]),
    assertion(D3 == [0-1r20, 1-9r20, 2-9r20, 3-1r20]),
    top_overflow_mass(A, 1, M1),
    assertion(M1 == 19r20),
    top_overflow_mass(A, 3, M3),
    assertion(M3 == 0).

%   Learning a quality, as a noiseless look (or looks repeated until
%   sure) would tell it: 3, 4 and 5 are all large (nothing to learn);
%   column 3 is zero, small or large.
test(quality_outcomes) :-
    above_top_agent(A),
    quality_outcomes(A, 1, O1),
    assertion(O1 = [1-pd([3-1r20, 4-9r20, 5-1r2], large)]),
    quality_outcomes(A, 3, O3),
    assertion(O3 = [1r20-pd([0-1], _), 9r10-pd([1-1r2, 2-1r2], _), 1r20-pd([3-1], _)]).

%   Only column 1 has counts the sensor sees alike, and its count
%   matters (it may hold the top count or more).
test(probe_candidates) :-
    above_top_agent(A),
    findall(C, probe_candidate(A, C), Cs),
    assertion(Cs == [1]).

%   The probe: one block from column 1 to column 2 (3, 4, 5 become
%   2, 3, 4: small tells 3 from the rest), then look at column 1 until
%   sure of its quality (at most 8 looks).
test(noisy_probe_chosen) :-
    above_top_agent(A),
    noisy_probe(A, Probe),
    assertion(Probe == [move(1, 2), settle(1, 8)]).

%   No probe when the sensor tells every possible count of every column
%   apart (seen zero: 0 or 1 block; seen small: 0 to 3 blocks, each seen
%   small with its own probability).
test(no_noisy_probe_without_a_candidate) :-
    width2(S),
    online_agent(S, probability, 0.1, 0.05, 0.99, [zero, small], A0),
    agent_after(observe(1), ok(zero), A0, A1),
    agent_after(observe(2), ok(small), A1, A2),
    assertion(\+ noisy_probe(A2, _)).

%   The last gamble (rule 12): columns 1 (1 or 2 blocks) and 2 (3 or 4)
%   with goal zero, large; the careful plan, which counts a column above
%   the top as a miss, moves nothing, so the robot gambles on the robust
%   plan, marks that it did, and does not undo the move afterwards.
test(last_gamble_is_not_undone) :-
    width2(S),
    online_agent(S, probability, 0.1, 0.05, 0.99, [zero, large], A0),
    foldl([Act-O, X0, X]>>agent_after(Act, ok(O), X0, X),
          [observe(1)-small, observe(2)-large, observe(1)-small, observe(2)-large],
          A0, A),
    agent_decision(A, D),
    assertion(D = do(move(1, 2), _)),
    D = do(_, A1),
    agent_after(move(1, 2), ok(true), A1, A2),
    agent_decision(A2, D2),
    assertion(\+ D2 = do(move(2, 1))),
    assertion(\+ D2 = do(move(2, 1), _)).

%   A pair of the full setting (noise 0.1, seed 1's pair 325) that
%   stopped `uncertain` with column 2 at 13 blocks before the probes
%   under noise: now the robot moves blocks out of a column that may be
%   above the top, looks, moves them back, and reaches the goal.
test(probe_reaches_goal) :-
    paper_scale(S),
    Req = _{scale:S, goal:[large, large, zero, zero, medium], noise:0.1,
            observe_cost:0.05, max_steps:100, initial:[9, 12, 4, 6, 0],
            seed:1000328},
    online_solve(Req, R),
    assertion(R.stopped == goal),
    assertion(R.achieved == [true, true, true, true, true]),
    assertion(R.final == [11, 12, 0, 0, 8]),
    findall(F, ( append(_, [M1, M2, O|_], R.events),
                 M1.action == move, M2.action == move,
                 M1.from == M2.from, M1.to == M2.to,
                 O.action == observe, O.column == M1.from,
                 F = M1.from ),
            Probed),
    assertion(Probed \== []).

:- end_tests(online_noise_rules).
