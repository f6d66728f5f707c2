:- module(test_optimal, []).

/*  Tests of qgolog_blocks_optimal: the paper's tables, the DESIGN example of a
    column that absorbs at the top, unreachable goals, input errors, and
    random cases on many scales against the brute-force planner
    qgolog_blocks_brute (same length, same closeness when unreachable, and
    every plan replays validly).

    The random cases are seeded; `./dev test` checks the first ones of
    each range, `./dev test --full` all of them (test/tier.pl).
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(qgolog/blocks/brute)).
:- use_module(library(qgolog/blocks/words)).
:- use_module(library(qgolog/blocks/plan_bound)).
:- use_module(library(qgolog/blocks/optimal_types)).
:- use_module(library(qgolog/blocks/optimal_destroy)).
:- use_module(library(qgolog/blocks/optimal_knapsack)).
:- use_module(library(yall)).
:- use_module(library(aggregate)).
:- use_module(tier).
:- use_module(closeness_oracle).

%   seeds(+From, +Quick, +Full, -To): the last seed of a range starting
%   at From, in this tier.
seeds(From, Quick, Full, To) :-
    tier_cases(Quick, Full, N),
    To is From + N - 1.

%   replay(+Scale, +Beliefs0, +Plan, -Beliefs): fails on an impossible move.
replay(Scale, Bs0, Plan, Bs) :-
    length(Bs0, N),
    numlist(1, N, Is),
    pairs_keys_values(Pairs0, Is, Bs0),
    list_to_assoc(Pairs0, A0),
    foldl(replay_move(Scale, N), Plan, A0, A),
    assoc_to_values(A, Bs).

replay_move(Scale, N, move(X,Y), A0, A) :-
    integer(X), integer(Y), X =\= Y,
    between(1, N, X), between(1, N, Y),
    get_assoc(X, A0, BX),
    take_possible(Scale, BX),
    belief_after_take(Scale, BX, BX1),
    get_assoc(Y, A0, BY),
    belief_after_put(Scale, BY, BY1),
    put_assoc(X, A0, BX1, A1),
    put_assoc(Y, A1, BY1, A).

%   plan_outcome(+Scale, +Observed, +Goal, +Plan, -Outcome)
plan_outcome(Scale, Observed, Goal, Plan, Outcome) :-
    maplist(observed_belief(Scale), Observed, Bs0),
    (   replay(Scale, Bs0, Plan, Bs)
    ->  beliefs_closeness(Scale, Goal, Bs, Close),
        length(Plan, N),
        Outcome = outcome(N, Close)
    ;   Outcome = invalid
    ).

paper_length(Observed, Goal, N, Reached) :-
    paper_scale(Scale),
    optimal_plan(Scale, Observed, Goal, Plan, Reached),
    plan_outcome(Scale, Observed, Goal, Plan, outcome(N, Close)),
    (   Reached == true
    ->  Close = 0-0
    ;   true
    ).

:- begin_tests(optimal_paper).

test(design_absorbing_column, N-R == 14-true) :-
    paper_length([small,zero,small,large,small],
                 [small,zero,zero,small,small], N, R).
test(table3, N-R == 9-true) :-
    paper_length([medium,small,zero,large,medium],
                 [small,small,medium,medium,small], N, R).
test(table4, N-R == 10-true) :-
    paper_length([large,medium,small,large,zero],
                 [medium,medium,large,medium,small], N, R).
test(table5_believed_goal, R == true) :-
    paper_length([medium,small,zero,medium,large],
                 [large,zero,small,small,large], _, R).
test(already_there, P-R == []-true) :-
    paper_scale(S),
    optimal_plan(S, [small,large], [small,large], P, R).
test(all_zero_unreachable, P-R == []-false) :-
    paper_scale(S),
    optimal_plan(S, [zero,zero,zero], [small,zero,medium], P, R).
test(too_few_blocks, R == false) :-
    paper_scale(S),
    optimal_plan(S, [small,zero], [medium,small], P, R),
    brute_plan(S, [small,zero], [medium,small], BP, false),
    plan_outcome(S, [small,zero], [medium,small], P, O),
    plan_outcome(S, [small,zero], [medium,small], BP, O).
test(many_columns, R == true) :-
    paper_scale(S),
    length(Obs, 2000),
    maplist(=(large), Obs),
    length(Goal, 2000),
    maplist(=(small), Goal),
    Goal = [_|Rest],
    optimal_plan(S, Obs, [large|Rest], P, R),
    plan_outcome(S, Obs, [large|Rest], P, outcome(N, 0-0)),
    N =:= 1999*7.

:- end_tests(optimal_paper).

:- begin_tests(optimal_errors).

test(length_mismatch, error(qgolog(column_count_mismatch(2, 1)))) :-
    paper_scale(S),
    optimal_plan(S, [small,zero], [small], _, _).
test(unknown_quality, error(qgolog(unknown_quality(huge, _)))) :-
    paper_scale(S),
    optimal_plan(S, [small,huge], [small,small], _, _).
test(not_a_list, error(type_error(list(atom), _))) :-
    paper_scale(S),
    optimal_plan(S, small, [small], _, _).
test(message_is_one_sentence, Text == "The goal names 1 columns but 2 were observed; they must match.") :-
    once(phrase(prolog:message(error(qgolog(column_count_mismatch(2, 1)), _)),
                [Format-Args])),
    format(string(Text), Format, Args).

:- end_tests(optimal_errors).

%   ---------------------------------------------------------------
%   Random cases against brute force
%   ---------------------------------------------------------------

%   random_case(-Scale, -Observed, -Goal): widths 1..6, 2..6 qualities,
%   as many columns (2..5) as keep the joint space small.
random_case(Scale, Observed, Goal) :-
    random_between(1, 6, Width),
    random_between(2, 6, NQ),
    numlist(1, NQ, Is),
    maplist([I, A]>>format(atom(A), 'q~w', [I]), Is, Names),
    width_scale(Width, Names, Scale),
    scale_top_count(Scale, Top),
    Cells is Top + 1,
    findall(N, ( between(2, 5, N), Cells^N =< 1200 ), Ns),
    (   Ns == []
    ->  N = 2
    ;   random_member(N, Ns)
    ),
    random_qualities(Names, N, Observed),
    random_qualities(Names, N, Goal).

random_qualities(Names, N, Qs) :-
    length(Qs, N),
    maplist(random_quality(Names), Qs).

random_quality(Names, Q) :-
    random_member(Q, Names).

%   case_agrees(+Seed, -Result): Result = ok or bad(...)
case_agrees(Seed, Result) :-
    set_random(seed(Seed)),
    random_case(Scale, Observed, Goal),
    brute_plan(Scale, Observed, Goal, BP, BR),
    optimal_plan(Scale, Observed, Goal, OP, OR),
    plan_outcome(Scale, Observed, Goal, BP, BO),
    plan_outcome(Scale, Observed, Goal, OP, OO),
    (   BR == OR, BO == OO,
        ( OR == true -> OO = outcome(_, 0-0) ; true )
    ->  Result = ok
    ;   Result = bad(Seed, Scale.name, Observed, Goal, BR-BO, OR-OO)
    ).

random_failures(From, To, Bad) :-
    findall(R, ( between(From, To, Seed),
                 case_agrees(Seed, R),
                 R \== ok ),
            Bad).

paper_case_agrees(Seed, Result) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    random_between(2, 3, N),
    random_qualities(Names, N, Observed),
    random_qualities(Names, N, Goal),
    brute_plan(Scale, Observed, Goal, BP, BR),
    optimal_plan(Scale, Observed, Goal, OP, OR),
    plan_outcome(Scale, Observed, Goal, BP, BO),
    plan_outcome(Scale, Observed, Goal, OP, OO),
    (   BR == OR, BO == OO
    ->  Result = ok
    ;   Result = bad(Seed, Observed, Goal, BR-BO, OR-OO)
    ).

:- begin_tests(optimal_random).

test(scales_1_to_1000, Bad == []) :-
    seeds(1, 100, 1000, To),
    random_failures(1, To, Bad).
test(scales_1001_to_2000, Bad == []) :-
    seeds(1001, 100, 1000, To),
    random_failures(1001, To, Bad).
test(paper_scale_500, Bad == []) :-
    seeds(1, 80, 500, To),
    findall(R, ( between(1, To, Seed),
                 paper_case_agrees(Seed, R),
                 R \== ok ),
            Bad).

%   The closeness lower bound never exceeds the closeness of the closest
%   situation that breadth-first search finds (the early stop of the
%   optimal planner's search relies on it).
bound_is_below_brute(Seed, Result) :-
    set_random(seed(Seed)),
    random_case(Scale, Observed, Goal),
    brute_plan(Scale, Observed, Goal, BP, _),
    plan_outcome(Scale, Observed, Goal, BP, outcome(_, Closest)),
    closeness_lower_bound(Scale, Observed, Goal, Bound),
    (   Bound @=< Closest
    ->  Result = ok
    ;   Result = bad(Seed, Observed, Goal, Bound, Closest)
    ).

test(closeness_bound_is_a_lower_bound, Bad == []) :-
    seeds(3001, 100, 400, To),
    findall(R, ( between(3001, To, Seed),
                 bound_is_below_brute(Seed, R),
                 R \== ok ),
            Bad).

:- end_tests(optimal_random).

%   ---------------------------------------------------------------
%   The per-column words solver (qgolog_blocks_words)
%   ---------------------------------------------------------------

%   Makespan of a permutation of two-machine jobs First-Second.
flow_makespan(Jobs, C) :-
    foldl(flow_step, Jobs, 0-0, _-C).

flow_step(A-B, C1-C2, E1-E2) :-
    E1 is C1 + A,
    E2 is max(E1, C2) + B.

best_permutation_makespan(Jobs, C) :-
    aggregate_all(min(M), ( permutation(Jobs, P), flow_makespan(P, M) ), C).

random_jobs(Jobs) :-
    random_between(0, 5, N),
    length(Jobs, N),
    maplist(random_job, Jobs).

random_job(A-B) :-
    random_between(0, 6, A),
    random_between(0, 6, B).

johnson_agrees(Seed, Result) :-
    set_random(seed(Seed)),
    random_jobs(Jobs),
    johnson_makespan(Jobs, J),
    best_permutation_makespan(Jobs, C),
    (   J =:= C
    ->  Result = ok
    ;   Result = bad(Jobs, J, C)
    ).

%   The lower bound never exceeds the brute-force optimum, and a plan of
%   words, when there is one, is as short and as close as brute force's.
words_agree(Seed, Result) :-
    set_random(seed(Seed)),
    random_case(Scale, Observed, Goal),
    brute_plan(Scale, Observed, Goal, BP, _),
    plan_outcome(Scale, Observed, Goal, BP, outcome(BN, BF-BD)),
    plan_lower_bound(Scale, Observed, Goal, Bound),
    (   Bound @> k(BF, BD, BN)
    ->  Result = bad(bound, Seed, Observed, Goal, Bound, BN-BF-BD)
    ;   words_plan(Scale, Observed, Goal, WP, Key)
    ->  plan_outcome(Scale, Observed, Goal, WP, WO),
        (   WO == outcome(BN, BF-BD), Key == k(BF, BD, BN)
        ->  Result = ok(words)
        ;   Result = bad(plan, Seed, Observed, Goal, WO, BN-BF-BD)
        )
    ;   Result = ok(none)
    ).

%   On the paper's scale with 4 columns, every words plan is as short and
%   as close as the exact joint search's.
paper_words_agree(Seed, Result) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    random_qualities(Names, 4, Observed),
    random_qualities(Names, 4, Goal),
    (   optimal_plan(Scale, Observed, Goal, WP, _, words)
    ->  qgolog_blocks_optimal_search:reduced_search(Scale, Observed, Goal, SP, _),
        plan_outcome(Scale, Observed, Goal, WP, WO),
        plan_outcome(Scale, Observed, Goal, SP, SO),
        (   WO == SO
        ->  Result = ok(words)
        ;   Result = bad(Seed, Observed, Goal, WO, SO)
        )
    ;   Result = ok(other)
    ).

:- begin_tests(optimal_words).

test(johnson_examples, Js == [0, 5, 3, 8]) :-
    maplist(johnson_makespan, [[], [3-2], [1-1, 1-1], [1-4, 3-1, 2-2]], Js).
test(johnson_is_the_best_permutation, Bad == []) :-
    seeds(1, 100, 300, To),
    findall(R, ( between(1, To, Seed),
                 johnson_agrees(Seed, R),
                 R \== ok ),
            Bad).
%   Many: words answer enough of the cases (a quarter; 40 of 150 on the
%   paper's scale) that the comparison is not vacuous.
test(words_against_brute_force, Bad-Many == []-true) :-
    seeds(5001, 150, 1200, To),
    findall(R, ( between(5001, To, Seed), words_agree(Seed, R) ), Rs),
    exclude(==(ok(words)), Rs, Rest),
    exclude(==(ok(none)), Rest, Bad),
    include(==(ok(words)), Rs, Ws),
    length(Rs, Cases),
    length(Ws, Words),
    (   Words * 4 > Cases
    ->  Many = true
    ;   Many = Words/Cases
    ).
test(words_against_search_paper_4_columns, Bad-Many == []-true) :-
    seeds(7001, 30, 150, To),
    findall(R, ( between(7001, To, Seed), paper_words_agree(Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    include(==(ok(words)), Rs, Ws),
    length(Rs, Cases),
    length(Ws, Words),
    (   Words * 15 > Cases * 4          % 40 of 150
    ->  Many = true
    ;   Many = Words/Cases
    ).
test(one_turn_words_closest, [Method-R-N-C == words-false-14-(1-0)]) :-
    paper_scale(S),
    O = [medium,medium,zero,medium,medium],
    G = [large,medium,large,small,zero],
    optimal_plan(S, O, G, P, R, Method),
    plan_outcome(S, O, G, P, outcome(N, C)).
%   The first bound says 28 moves (its measures minimised apart); the
%   coupled knapsack proves 29, which one-turn words meet.
test(coupled_bound_proves, [Method-R-N-C == words-false-29-(1-2)]) :-
    paper_scale(S),
    O = [large,large,large,medium,zero],
    G = [small,zero,zero,zero,zero],
    plan_lower_bound(S, O, G, k(1, 2, 28)),
    optimal_plan(S, O, G, P, R, Method),
    plan_outcome(S, O, G, P, outcome(N, C)).
%   Twelve columns (the lexical planner's closeness bound there): the
%   knapsack per sum of changes gives the figures it gave as a list of
%   all pairs sorted per sum; the lexical plans reach exactly them.
test(plan_bound_twelve_columns) :-
    paper_scale(S),
    O1 = [zero,zero,medium,medium,zero,zero,small,small,zero,large,zero,zero],
    G1 = [medium,large,small,zero,small,large,zero,large,large,zero,small,large],
    plan_lower_bound(S, O1, G1, K1),
    assertion(K1 == k(4, 9, 29)),
    O2 = [large,large,zero,zero,large,zero,zero,small,zero,large,medium,large],
    G2 = [large,large,large,large,large,large,medium,medium,medium,small,large,large],
    plan_lower_bound(S, O2, G2, K2),
    assertion(K2 == k(4, 10, 20)),
    optimal_plan(S, O1, G1, P1, false, _),
    plan_outcome(S, O1, G1, P1, outcome(N1, C1)),
    assertion(N1-C1 == 29-(4-9)),
    optimal_plan(S, O2, G2, P2, false, _),
    plan_outcome(S, O2, G2, P2, outcome(N2, C2)),
    assertion(N2-C2 == 20-(4-10)).
%   Column 2 needs t^3 p^2 t^2 (two turns): the bound is not met by
%   one-turn words, and exact search answers.
test(two_turns_fall_back_to_search, [Method-N-C == search-15-(1-1)]) :-
    paper_scale(S),
    O = [zero,small,medium,medium,zero],
    G = [zero,zero,zero,small,zero],
    \+ words_plan(S, O, G, _, _),
    optimal_plan(S, O, G, P, false, Method),
    plan_outcome(S, O, G, P, outcome(N, C)).

:- end_tests(optimal_words).

%   ---------------------------------------------------------------
%   The type-level method (qgolog_blocks_optimal_types)
%   ---------------------------------------------------------------

%   The type-level bound never exceeds the brute-force optimum, and a
%   type-level plan, when there is one, replays to exactly the optimum
%   (same closeness, same length) and to the key it claims.
types_agree(Seed, Result) :-
    set_random(seed(Seed)),
    random_case(Scale, Observed, Goal),
    brute_plan(Scale, Observed, Goal, BP, _),
    plan_outcome(Scale, Observed, Goal, BP, outcome(BN, BF-BD)),
    types_lower_bound(Scale, Observed, Goal, Bound),
    (   Bound @> k(BF, BD, BN)
    ->  Result = bad(bound, Seed, Observed, Goal, Bound, BN-BF-BD)
    ;   types_plan(Scale, Observed, Goal, TP, Key)
    ->  plan_outcome(Scale, Observed, Goal, TP, TO),
        (   TO == outcome(BN, BF-BD), Key == k(BF, BD, BN), Key == Bound
        ->  Result = ok(types)
        ;   Result = bad(plan, Seed, Observed, Goal, Key, TO, BN-BF-BD)
        )
    ;   Result = ok(none)
    ).

%   On the paper's scale, 9 to 16 columns (too many for brute force):
%   where the per-column words solver proves a plan too, both proofs
%   give the same closeness and length.
types_words_agree(Seed, Result) :-
    set_random(seed(Seed)),
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    random_between(9, 16, N),
    random_qualities(Names, N, Observed),
    random_qualities(Names, N, Goal),
    (   types_plan(Scale, Observed, Goal, TP, Key)
    ->  plan_outcome(Scale, Observed, Goal, TP, outcome(TN, TC)),
        Key = k(F, D, L),
        (   TN =:= L, TC == F-D
        ->  (   words_plan(Scale, Observed, Goal, _, WKey)
            ->  (   WKey == Key
                ->  Result = ok(both)
                ;   Result = bad(Seed, Observed, Goal, Key, WKey)
                )
            ;   Result = ok(types)
            )
        ;   Result = bad(replay, Seed, Observed, Goal, Key, TN-TC)
        )
    ;   Result = ok(none)
    ).

:- begin_tests(optimal_types).

test(documented_example, K == k(2, 6, 6)) :-
    paper_scale(S),
    types_plan(S, [small,small,medium,zero], [large,large,large,small], _, K).
test(too_few_blocks, [K-O == k(1, 2, 3)-outcome(3, 1-2)]) :-
    paper_scale(S),
    types_plan(S, [small,zero], [medium,small], P, K),
    plan_outcome(S, [small,zero], [medium,small], P, O).
%   Blocks must be destroyed (the DESIGN example): the bound allows it,
%   the plan never does, so the method declines and says nothing.
test(declines_when_blocks_are_destroyed, [fail]) :-
    paper_scale(S),
    types_plan(S, [small,zero,small,large,small],
               [small,zero,zero,small,small], _, _).
%   Many: the method answers enough cases (a third) that the comparison
%   is not vacuous (305 of the first 600 seeds).
test(types_against_brute_force, Bad-Many == []-true) :-
    seeds(1, 250, 3000, To),
    findall(R, ( between(1, To, Seed), types_agree(Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    include(==(ok(types)), Rs, Ts),
    length(Rs, Cases),
    length(Ts, Types),
    (   Types * 3 > Cases
    ->  Many = true
    ;   Many = Types/Cases
    ).
test(types_against_words_9_to_16_columns, Bad-Many == []-true) :-
    seeds(9001, 20, 200, To),
    findall(R, ( between(9001, To, Seed), types_words_agree(Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    include(==(ok(both)), Rs, Both),
    length(Both, NB),
    (   NB > 0
    ->  Many = true
    ;   Many = NB
    ).

:- end_tests(optimal_types).

%   ---------------------------------------------------------------
%   Plans that destroy blocks, over column types
%   (qgolog_blocks_optimal_destroy)
%   ---------------------------------------------------------------

%   scale_file_named(+Name, -Scale): scales/Name.json beside test/.
scale_file_named(Name, Scale) :-
    source_file(test_optimal:scale_file_named(_, _), Here),
    file_directory_name(Here, TestDir),
    format(atom(Rel), '../scales/~w.json', [Name]),
    directory_file_path(TestDir, Rel, File),
    scale_from_file(File, Scale).

%   destroy_agrees(+Draw, +Seed, -Result): the destroying bound never
%   exceeds the brute-force optimum, and a destroying plan, when there
%   is one, replays to exactly the optimum (closeness and length) and to
%   the key it claims.  The method is forced (destroy_plan/5 directly),
%   whatever optimal_plan/6 would choose for so few columns.
destroy_agrees(Draw, Seed, Result) :-
    set_random(seed(Seed)),
    draw_case(Draw, Scale, Observed, Goal),
    brute_plan(Scale, Observed, Goal, BP, _),
    plan_outcome(Scale, Observed, Goal, BP, outcome(BN, BF-BD)),
    Best = k(BF, BD, BN),
    (   destroy_lower_bound(Scale, Observed, Goal, Bound),
        Bound @> Best
    ->  Result = bad(bound, Seed, Observed, Goal, Bound, Best)
    ;   destroy_plan(Scale, Observed, Goal, DP, Key)
    ->  plan_outcome(Scale, Observed, Goal, DP, DO),
        (   DO == outcome(BN, BF-BD), Key == Best
        ->  Result = ok(destroy)
        ;   Result = bad(plan, Seed, Observed, Goal, Key, DO, Best)
        )
    ;   Result = ok(none)
    ).

%   draw_case(+Draw, -Scale, -Observed, -Goal): random (the scales of
%   random_case/3), or a named scale with 2..4 columns (2..3 on the
%   wider scales in the quick tier: brute force takes about half a
%   second on 4 of their columns).
draw_case(random, Scale, Observed, Goal) :-
    random_case(Scale, Observed, Goal).
draw_case(scale(Name), Scale, Observed, Goal) :-
    (   Name == paper
    ->  paper_scale(Scale)
    ;   scale_file_named(Name, Scale)
    ),
    scale_quality_names(Scale, Names),
    (   ( tier(full) ; Name == width3 )
    ->  MaxN = 4
    ;   MaxN = 3
    ),
    random_between(2, MaxN, N),
    random_qualities(Names, N, Observed),
    random_qualities(Names, N, Goal).

destroy_sweep(Draw, From, Quick, Full, Bad, Covered, Cases) :-
    seeds(From, Quick, Full, To),
    findall(R, ( between(From, To, Seed), destroy_agrees(Draw, Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    include(==(ok(destroy)), Rs, Ds),
    length(Ds, Covered),
    length(Rs, Cases).

%   6 to 8 columns on a scale (too many for brute force): where the
%   destroying method proves a plan, the optimal planner (for so few
%   columns: monotone, absorbing, words or the exact search) proves the
%   same closeness and length.
destroy_exact_agrees(Name, Seed, Result) :-
    set_random(seed(Seed)),
    (   Name == paper
    ->  paper_scale(Scale)
    ;   scale_file_named(Name, Scale)
    ),
    scale_quality_names(Scale, Names),
    random_between(6, 8, N),
    random_qualities(Names, N, Observed),
    random_qualities(Names, N, Goal),
    (   destroy_plan(Scale, Observed, Goal, DP, Key)
    ->  optimal_plan(Scale, Observed, Goal, OP, _, Method),
        plan_outcome(Scale, Observed, Goal, DP, outcome(DN, DC)),
        plan_outcome(Scale, Observed, Goal, OP, outcome(ON, OC)),
        Key = k(F, D, L),
        (   DN =:= L, DC == F-D, ON =:= L, OC == F-D
        ->  Result = ok(Method)
        ;   Result = bad(Seed, Observed, Goal, Key, DN-DC, Method-ON-OC)
        )
    ;   Result = ok(none)
    ).

%   knapsack_window/5 against enumeration: random groups (1-3 types of
%   1-4 columns, 2-4 options of weight 0-6, one of weight 0, costs
%   -5..30), a random window and target.  found(Cost, Counts) must be
%   the least cost in the window (=< target) with Counts a choice of that
%   cost; none must mean there is no such choice; unknown is allowed
%   (the proof does not apply) but must be rare.
random_groups(Groups) :-
    random_between(1, 3, NG),
    numlist(1, NG, Ids),
    maplist(random_group, Ids, Groups).

random_group(Id, g(Id, N, Opts)) :-
    random_between(1, 4, N),
    random_between(2, 4, NO),
    numlist(1, NO, Es),
    maplist(random_option, Es, Opts0),
    Opts0 = [o(E1, _, C1)|Rest],
    Opts = [o(E1, 0, C1)|Rest].

random_option(E, o(E, W, C)) :-
    random_between(0, 6, W),
    random_between(-5, 30, C).

%   All choices: per group, a multiset of N options (counts per option).
choice_sum(Groups, W, C) :-
    foldl(group_choice, Groups, 0-0, W-C).

group_choice(g(_, N, Opts), W0-C0, W-C) :-
    length(Opts, NO),
    NO1 is NO - 1,
    multiset_counts(NO1, N, Opts, W0-C0, W-C).

multiset_counts(0, N, [o(_, WE, CE)], W0-C0, W-C) :-
    !,
    W is W0 + N * WE,
    C is C0 + N * CE.
multiset_counts(K, N, [o(_, WE, CE)|Os], W0-C0, W-C) :-
    between(0, N, M),
    W1 is W0 + M * WE,
    C1 is C0 + M * CE,
    N1 is N - M,
    K1 is K - 1,
    multiset_counts(K1, N1, Os, W1-C1, W-C).

counts_cost(Groups, Counts, W, C) :-
    foldl(count_cost(Groups), Counts, 0-0, W-C).

count_cost(Groups, Id-E-K, W0-C0, W-C) :-
    memberchk(g(Id, _, Opts), Groups),
    memberchk(o(E, WE, CE), Opts),
    W is W0 + K * WE,
    C is C0 + K * CE.

window_agrees(Seed, Result) :-
    set_random(seed(Seed)),
    random_groups(Groups),
    random_between(0, 30, Lo),
    random_between(Lo, 40, Hi),
    (   random_between(0, 1, 0)
    ->  Target = none
    ;   random_between(-10, 80, Target)
    ),
    findall(C, ( choice_sum(Groups, W, C), W >= Lo, W =< Hi,
                 ( Target == none -> true ; C =< Target ) ),
            Cs),
    knapsack_window(Groups, Lo, Hi, Target, Res),
    (   Res = found(Cost, Counts)
    ->  (   min_list(Cs, Cost),
            counts_cost(Groups, Counts, CW, Cost),
            CW >= Lo, CW =< Hi
        ->  Result = ok(found)
        ;   Result = bad(Seed, Groups, Lo-Hi-Target, Res, Cs)
        )
    ;   Res == none
    ->  (   Cs == []
        ->  Result = ok(none)
        ;   Result = bad(Seed, Groups, Lo-Hi-Target, none, Cs)
        )
    ;   Result = ok(unknown)
    ).

:- begin_tests(optimal_destroy).

test(knapsack_window_against_enumeration, Bad-Rare == []-true) :-
    seeds(50001, 300, 5000, To),
    findall(R, ( between(50001, To, Seed), window_agrees(Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    include(==(ok(unknown)), Rs, Us),
    length(Us, NU),
    length(Rs, NR),
    (   NU * 10 < NR
    ->  Rare = true
    ;   Rare = NU/NR
    ).

%   70 columns seen large, goal zero: a column comes down to position 1
%   (zero) at most, and none can take a block there (position 2 is a
%   tie, not zero), so every column but the last absorbing one ends at
%   zero: 69 * 11 moves, the absorbing column stays large (distance 3).
test(all_large_to_zero, K-O == k(1, 3, 759)-outcome(759, 1-3)) :-
    paper_scale(S),
    length(Obs, 70),
    maplist(=(large), Obs),
    length(G, 70),
    maplist(=(zero), G),
    destroy_plan(S, Obs, G, P, K),
    plan_outcome(S, Obs, G, P, O).
test(all_large_to_zero_brute_3, K-O == k(1, 3, 22)-outcome(22, 1-3)) :-
    paper_scale(S),
    Obs = [large, large, large],
    G = [zero, zero, zero],
    destroy_plan(S, Obs, G, P, K),
    plan_outcome(S, Obs, G, P, O),
    brute_plan(S, Obs, G, BP, false),
    plan_outcome(S, Obs, G, BP, O).
%   The DESIGN example (reachable, one absorbing column, two lenders).
test(design_example, K == k(0, 0, 14)) :-
    paper_scale(S),
    destroy_plan(S, [small,zero,small,large,small],
                 [small,zero,zero,small,small], _, K).
%   Nothing needs destroying: the method does not apply.
test(declines_without_destroying, [fail]) :-
    paper_scale(S),
    destroy_plan(S, [small,zero], [medium,small], _, _).
%   Many: the method answers a fifth of the random cases (a sixth of the
%   cases of 2-3 columns on one scale), so the comparison is not vacuous.
test(destroy_against_brute_force_random, Bad-Many == []-true) :-
    destroy_sweep(random, 20001, 100, 1500, Bad, Covered, Cases),
    (   Covered * 5 > Cases
    ->  Many = true
    ;   Many = Covered/Cases
    ).
test(destroy_against_brute_force_scales,
     [forall(member(Name, [paper, width3, fine])), Bad-Many == []-true]) :-
    destroy_sweep(scale(Name), 30001, 40, 600, Bad, Covered, Cases),
    (   Covered * 6 > Cases
    ->  Many = true
    ;   Many = Covered/Cases
    ).
test(destroy_against_exact_6_to_8_columns,
     [forall(member(Name, [paper, width3])), Bad-Many == []-true]) :-
    seeds(40001, 12, 150, To),
    findall(R, ( between(40001, To, Seed),
                 destroy_exact_agrees(Name, Seed, R) ), Rs),
    exclude([R]>>( R = ok(_) ), Rs, Bad),
    exclude(==(ok(none)), Rs, Both),
    length(Both, NB),
    (   NB > 0
    ->  Many = true
    ;   Many = NB
    ).

:- end_tests(optimal_destroy).
