:- module(test_models, []).

/*  Tests of the belief models (qgolog_qbelief_model and the modules behind it)
    and of the observation noise model.  The exact models are checked
    against brute force: every true count of the observed interval is
    simulated through the moves (a take from 0 fails and moves nothing).
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(random)).
:- use_module(tier).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/qbelief/model)).
:- use_module(library(qgolog/qbelief/noise)).

%   Scales used below: the paper's, equal widths 2 and 3, and one with
%   unequal widths and a one-count quality in the middle.
test_scale(S) :-
    paper_scale(S).
test_scale(S) :-
    width_scale(2, [zero, small, medium, large], S).
test_scale(S) :-
    width_scale(3, [zero, small, large], S).
test_scale(S) :-
    scale_from_json(_{name:odd,
                      qualities:[_{name:none, min:0, max:0},
                                 _{name:one, min:1, max:1},
                                 _{name:few, min:2, max:3},
                                 _{name:many, min:4, max:8}]}, S).

%   Every sequence of take/put of length 0..5.
op_sequence(Ops) :-
    op_sequence(5, Ops).

op_sequence(MaxLength, Ops) :-
    between(0, MaxLength, L),
    length(Ops, L),
    maplist([O]>>member(O, [take, put]), Ops).

%   The sweeps that also range over observations: sequences of length
%   0..4 in the quick tier, 0..5 with --full.
observed_op_sequence(Ops) :-
    tier_cases(4, 5, MaxLength),
    op_sequence(MaxLength, Ops).

world_op(take, N0, N) :-
    N is max(0, N0 - 1).
world_op(put, N0, N) :-
    N is N0 + 1.

model_op(M, S, Op, B0, B) :-
    model_op_(Op, M, S, B0, B).

model_op_(take, M, S, B0, B) :-
    model_take(M, S, B0, B).
model_op_(put, M, S, B0, B) :-
    model_put(M, S, B0, B).

%   The final counts, one per initial count of Q's interval.
brute_finals(S, Q, Ops, Finals) :-
    scale_quality_interval(S, Q, L, H),
    findall(F, ( between(L, H, N0), foldl(world_op, Ops, N0, F) ), Finals).

%   The distribution of Finals, each equally likely.
finals_distribution(Finals, Dist) :-
    length(Finals, W),
    msort(Finals, Sorted),
    clumped_pairs(Sorted, Clumps),
    maplist({W}/[N-C, N-P]>>(P is C rdiv W), Clumps, Dist).

clumped_pairs(Sorted, Clumps) :-
    clumped(Sorted, Clumps).

degrees_ok(Pairs) :-
    pairs_values(Pairs, Ds),
    sum_list(Ds, Sum),
    Sum =:= 1,
    forall(member(D, Ds), ( D >= 0, D =< 1 )).

main_is_max(Pairs, Main) :-
    pairs_values(Pairs, Ds),
    max_list(Ds, Max),
    memberchk(Main-DM, Pairs),
    DM =:= Max.

:- begin_tests(interval_model).

test(initial) :-
    paper_scale(S),
    model_initial(interval, S, medium, [], B),
    assertion(B == iv(5, 8, medium)),
    model_degrees(interval, S, B, Ds),
    assertion(Ds == [zero-0, small-0, medium-1, large-0]).

test(take_from_zero_stays) :-
    paper_scale(S),
    model_initial(interval, S, zero, [], B0),
    model_take(interval, S, B0, B),
    assertion(B == iv(0, 0, zero)).

test(take_may_fail) :-
    paper_scale(S),
    model_initial(interval, S, small, [], B0),
    assertion(\+ model_take_may_fail(interval, B0)),
    model_take(interval, S, B0, B1),
    assertion(B1 == iv(0, 3, small)),
    assertion(model_take_may_fail(interval, B1)),
    model_take(interval, S, B1, B2),
    assertion(B2 == iv(0, 2, small)).

test(tie_keeps_previous) :-
    paper_scale(S),
    model_initial(interval, S, small, [], B0),
    model_put(interval, S, B0, B1),
    model_put(interval, S, B1, B2),
    model_degrees(interval, S, B2, Ds),
    assertion(Ds == [zero-0, small-1r2, medium-1r2, large-0]),
    assertion(B2 == iv(3, 6, small)),
    model_put(interval, S, B2, B3),
    assertion(B3 == iv(4, 7, medium)).

test(above_the_top) :-
    paper_scale(S),
    model_initial(interval, S, large, [], B0),
    model_put(interval, S, B0, B1),
    model_degrees(interval, S, B1, Ds),
    assertion(Ds == [zero-0, small-0, medium-0, large-3r4, above-1r4]).

test(prior_hull) :-
    paper_scale(S),
    model_initial(interval, S, medium, [prior([6-1r2, 7-0.5])], B),
    assertion(B == iv(6, 7, medium)).

test(brute_force_sets,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(interval, S, Q, [], B0),
    foldl(model_op(interval, S), Ops, B0, iv(L, H, _)),
    brute_finals(S, Q, Ops, Finals),
    sort(Finals, Set),
    numlist(L, H, Interval),
    assertion(Set == Interval).

test(degrees_and_main,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(interval, S, Q, [], B0),
    foldl(model_op(interval, S), Ops, B0, B),
    model_degrees(interval, S, B, Ds),
    assertion(degrees_ok(Ds)),
    model_main(interval, S, B, Main),
    assertion(main_is_max(Ds, Main)).

test(observe_exact) :-
    paper_scale(S),
    model_initial(interval, S, small, [], B0),
    model_put(interval, S, B0, B1),
    model_put(interval, S, B1, B2),
    model_observe(interval, S, medium, 0, B2, B),
    assertion(B == iv(5, 6, medium)).

test(observe_noisy_widens) :-
    paper_scale(S),
    model_initial(interval, S, small, [], B0),
    model_put(interval, S, B0, B1),
    model_put(interval, S, B1, B2),
    model_observe(interval, S, medium, 1r10, B2, B),
    assertion(B == iv(4, 6, medium)).

test(observe_brute_force,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              member(Seen, Qs), member(E, [0, 1r10, 1r4]),
              observed_op_sequence(Ops) ))) :-
    model_initial(interval, S, Q, [], B0),
    foldl(model_op(interval, S), Ops, B0, B1),
    brute_finals(S, Q, Ops, Finals),
    include({S, E, Seen}/[N]>>( seen_likelihood(S, E, N, Seen, P), P > 0 ), Finals, Kept0),
    sort(Kept0, Kept),
    (   Kept == []
    ->  catch(model_observe(interval, S, Seen, E, B1, _), Err, true),
        assertion(subsumes_term(error(qgolog(inconsistent_observation(_, _)), _), Err))
    ;   model_observe(interval, S, Seen, E, B1, iv(L, H, _)),
        numlist(L, H, Interval),
        assertion(Kept == Interval)
    ).

:- end_tests(interval_model).

:- begin_tests(probability_model).

test(initial_uniform) :-
    paper_scale(S),
    model_initial(probability, S, small, [], B),
    assertion(B == pd([1-1r4, 2-1r4, 3-1r4, 4-1r4], small)).

test(take_from_empty_moves_nothing) :-
    paper_scale(S),
    model_initial(probability, S, small, [], B0),
    model_take(probability, S, B0, B1),
    model_take(probability, S, B1, B2),
    assertion(B2 == pd([0-1r2, 1-1r4, 2-1r4], small)),
    assertion(model_take_may_fail(probability, B2)),
    assertion(model_take_possible(probability, S, B2)).

test(given_prior) :-
    paper_scale(S),
    model_initial(probability, S, medium, [prior([8-0.25, 5-0.75])], B),
    assertion(B == pd([5-3r4, 8-1r4], medium)),
    model_degrees(probability, S, B, Ds),
    assertion(Ds == [zero-0, small-0, medium-1, large-0]).

test(brute_force_distributions,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(probability, S, Q, [], B0),
    foldl(model_op(probability, S), Ops, B0, pd(Dist, _)),
    brute_finals(S, Q, Ops, Finals),
    finals_distribution(Finals, Brute),
    assertion(Dist == Brute).

test(degrees_and_main,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(probability, S, Q, [], B0),
    foldl(model_op(probability, S), Ops, B0, B),
    model_degrees(probability, S, B, Ds),
    assertion(degrees_ok(Ds)),
    model_main(probability, S, B, Main),
    assertion(main_is_max(Ds, Main)).

test(bayes_brute_force,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              member(Seen, Qs), member(E, [0, 1r10, 0.25]),
              observed_op_sequence(Ops) ))) :-
    model_initial(probability, S, Q, [], B0),
    foldl(model_op(probability, S), Ops, B0, B1),
    brute_finals(S, Q, Ops, Finals),
    finals_distribution(Finals, Prior),
    findall(N-J, ( member(N-P, Prior),
                   seen_likelihood(S, E, N, Seen, L),
                   J is P * L, J > 0 ), Joint),
    pairs_values(Joint, Js),
    sum_list(Js, Z),
    (   Z =:= 0
    ->  catch(model_observe(probability, S, Seen, E, B1, _), Err, true),
        assertion(subsumes_term(error(qgolog(inconsistent_observation(_, _)), _), Err))
    ;   maplist({Z}/[N-J, N-P]>>(P is J rdiv Z), Joint, Posterior),
        model_observe(probability, S, Seen, E, B1, pd(Dist, _)),
        assertion(Dist == Posterior)
    ).

test(observe_noise_free_restricts) :-
    paper_scale(S),
    model_initial(probability, S, small, [], B0),
    foldl(model_op(probability, S), [put, put], B0, B1),
    model_observe(probability, S, medium, 0, B1, B),
    assertion(B == pd([5-1r2, 6-1r2], medium)).

test(interval_is_support_of_probability,
     forall(( test_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(probability, S, Q, [], P0),
    model_initial(interval, S, Q, [], I0),
    foldl(model_op(probability, S), Ops, P0, pd(Dist, _)),
    foldl(model_op(interval, S), Ops, I0, iv(L, H, _)),
    pairs_keys(Dist, Counts),
    numlist(L, H, Interval),
    assertion(Counts == Interval).

:- end_tests(probability_model).

:- begin_tests(paper_model).

test(wraps_paper) :-
    paper_scale(S),
    model_initial(paper, S, medium, [], B0),
    assertion(B0 == pb(8, medium)),
    model_take(paper, S, B0, B1),
    belief_after_take(S, B0, B1p),
    assertion(B1 == B1p),
    model_degrees(paper, S, B1, Ds),
    assertion(Ds == [zero-0, small-1r4, medium-3r4, large-0]),
    model_main(paper, S, B1, Main),
    assertion(Main == medium),
    assertion(\+ model_take_may_fail(paper, B1)).

test(saturates_at_top) :-
    paper_scale(S),
    model_initial(paper, S, large, [], B0),
    model_put(paper, S, B0, B1),
    assertion(B1 == B0).

test(zero_take_impossible) :-
    paper_scale(S),
    model_initial(paper, S, zero, [], B0),
    assertion(\+ model_take_possible(paper, S, B0)),
    catch(model_take(paper, S, B0, _), E, true),
    assertion(subsumes_term(error(domain_error(take_possible, _), _), E)).

test(observe_resets) :-
    paper_scale(S),
    model_initial(paper, S, medium, [], B0),
    model_put(paper, S, B0, B1),
    model_observe(paper, S, large, 0.1, B1, B),
    assertion(B == pb(12, large)).

test(degrees_sum_to_one,
     forall(( paper_scale(S), scale_quality_names(S, Qs), member(Q, Qs),
              op_sequence(Ops) ))) :-
    model_initial(paper, S, Q, [], B0),
    (   foldl(paper_op(S), Ops, B0, B)
    ->  model_degrees(paper, S, B, Ds),
        assertion(degrees_ok(Ds))
    ;   true
    ).

paper_op(S, Op, B0, B) :-
    paper_op_(Op, S, B0, B).

paper_op_(take, S, B0, B) :-
    model_take_possible(paper, S, B0),
    model_take(paper, S, B0, B).
paper_op_(put, S, B0, B) :-
    model_put(paper, S, B0, B).

:- end_tests(paper_model).

:- begin_tests(noise).

test(borders) :-
    paper_scale(S),
    seen_distribution(S, 1r10, 0, D0),
    assertion(D0 == [zero-9r10, small-1r10]),
    seen_distribution(S, 1r10, 4, D4),
    assertion(D4 == [small-9r10, medium-1r10]),
    seen_distribution(S, 1r10, 5, D5),
    assertion(D5 == [small-1r10, medium-9r10]),
    seen_distribution(S, 1r10, 6, D6),
    assertion(D6 == [medium-1]),
    seen_distribution(S, 1r10, 12, D12),
    assertion(D12 == [large-1]),
    seen_distribution(S, 1r10, 13, D13),
    assertion(D13 == [large-1]).

test(one_count_interval) :-
    test_scale(S),
    S.name == odd,
    !,
    seen_distribution(S, 0.2, 1, D),
    assertion(D == [none-1r5, one-3r5, few-1r5]).

test(noise_free) :-
    paper_scale(S),
    forall(between(0, 12, N),
           ( seen_distribution(S, 0, N, D),
             count_quality(S, N, Q),
             assertion(D == [Q-1]) )).

test(likelihoods_sum_to_one,
     forall(( test_scale(S), member(E, [0, 1r10, 0.3, 49r100]),
              scale_top_count(S, Top), T2 is Top + 2, between(0, T2, N) ))) :-
    seen_distribution(S, E, N, D),
    pairs_values(D, Ps),
    sum_list(Ps, Sum),
    assertion(Sum =:= 1),
    assertion(forall(member(P, Ps), P > 0)).

test(sample_by_u) :-
    paper_scale(S),
    seen_quality_sample(S, 1r10, 5, 0.05, Q1),
    assertion(Q1 == small),
    seen_quality_sample(S, 1r10, 5, 0.5, Q2),
    assertion(Q2 == medium),
    seen_quality_sample(S, 1r10, 5, 0.99999, Q3),
    assertion(Q3 == medium).

test(sampler_reproducible) :-
    paper_scale(S),
    numlist(0, 12, Counts),
    set_random(seed(42)),
    noisy_observations(S, 0.25, Counts, Q1),
    set_random(seed(42)),
    noisy_observations(S, 0.25, Counts, Q2),
    assertion(Q1 == Q2).

test(sampler_frequency) :-
    paper_scale(S),
    set_random(seed(7)),
    length(Xs, 4000),
    maplist({S}/[Q]>>noisy_observation(S, 1r4, 5, Q), Xs),
    aggregate_all(count, member(small, Xs), NSmall),
    F is NSmall / 4000,
    assertion(abs(F - 0.25) < 0.03),
    assertion(forall(member(X, Xs), memberchk(X, [small, medium]))).

:- end_tests(noise).

:- begin_tests(model_errors).

message_line(E, Line) :-
    message_string(E, Line).

message_string(E, Line) :-
    phrase(prolog:message(E), Lines),
    with_output_to(string(Line),
                   print_message_lines(current_output, '', Lines)).

one_sentence_naming(E, Value) :-
    message_line(E, Line),
    split_string(Line, "\n", "", Parts),
    exclude(==(""), Parts, [_]),
    format(string(V), "~w", [Value]),
    sub_string(Line, _, _, _, V).

bad(Goal, Formal) :-
    catch(( Goal, Caught = none ), E, Caught = E),
    assertion(subsumes_term(error(Formal, _), Caught)).

test(prior_sum) :-
    paper_scale(S),
    G = model_initial(probability, S, medium, [prior([5-1r2, 6-1r4])], _),
    bad(G, qgolog(bad_prior(_, sum(3r4)))),
    catch(G, E, true),
    assertion(one_sentence_naming(E, '3r4')).

test(prior_outside) :-
    paper_scale(S),
    G = model_initial(probability, S, medium, [prior([4-1r2, 6-1r2])], _),
    bad(G, qgolog(bad_prior(_, outside(4, medium, 5, 8)))),
    catch(G, E, true),
    assertion(one_sentence_naming(E, 'count 4')).

test(prior_outside_interval_model) :-
    paper_scale(S),
    bad(model_initial(interval, S, small, [prior([9-1])], _),
        qgolog(bad_prior(_, outside(9, small, 1, 4)))).

test(prior_negative) :-
    paper_scale(S),
    bad(model_initial(probability, S, medium, [prior([5-(-1r2), 6-3r2])], _),
        qgolog(bad_prior(_, negative(5, -1r2)))).

test(prior_duplicate) :-
    paper_scale(S),
    bad(model_initial(probability, S, medium, [prior([5-1r2, 5-1r2])], _),
        qgolog(bad_prior(_, duplicate(5)))).

test(prior_not_pairs) :-
    paper_scale(S),
    bad(model_initial(probability, S, medium, [prior(foo)], _),
        qgolog(bad_prior(foo, not_pairs))).

test(noise_half) :-
    paper_scale(S),
    model_initial(probability, S, medium, [], B),
    G = model_observe(probability, S, medium, 0.5, B, _),
    bad(G, qgolog(bad_noise(0.5))),
    catch(G, E, true),
    assertion(one_sentence_naming(E, '0.5')).

test(noise_negative) :-
    paper_scale(S),
    model_initial(interval, S, medium, [], B),
    bad(model_observe(interval, S, medium, -1r10, B, _),
        qgolog(bad_noise(-1r10))).

test(noise_not_number) :-
    paper_scale(S),
    bad(seen_distribution(S, high, 3, _), qgolog(bad_noise(high))).

test(unknown_model) :-
    paper_scale(S),
    G = model_initial(fuzzy, S, medium, [], _),
    bad(G, qgolog(unknown_model(fuzzy, _))),
    catch(G, E, true),
    assertion(one_sentence_naming(E, fuzzy)).

test(unknown_quality) :-
    paper_scale(S),
    bad(model_initial(probability, S, huge, [], _),
        qgolog(unknown_quality(huge, _))).

test(impossible_observation) :-
    paper_scale(S),
    model_initial(probability, S, large, [], B),
    G = model_observe(probability, S, zero, 1r10, B, _),
    bad(G, qgolog(inconsistent_observation(zero, _))),
    catch(G, E, true),
    assertion(one_sentence_naming(E, zero)).

:- end_tests(model_errors).
