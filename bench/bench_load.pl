/*  Benchmark of domain loading and first use of actions (not a test).

        swipl -p library=prolog bench/bench_load.pl

    A generated card game: 52 cards, prim_action(swap(C1, C2, K)) for
    every two different cards and K in 1..110, i.e. 291,720 ground
    actions.  Loading must not enumerate them (issue 10: < 1 s); the
    figures are the load time, the time of the first use of one action
    (its laws compiled), and the time to enumerate every action of one
    pattern swap(c(clubs,1), C2, K) (5,610 actions).  Then the same for
    the paper's domain, domains/moving_blocks.pl.
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).

:- initialization(main, main).

card_clauses([ suit(S) :- member(S, [clubs, diamonds, hearts, spades]),
               rank(R) :- between(1, 13, R),
               (card(c(S, R)) :- suit(S), rank(R)),
               (prim_action(swap(C1, C2, K)) :- card(C1), card(C2), C1 \== C2,
                                                between(1, 110, K)),
               (prim_fluent(holder(C)) :- card(C)),
               (initially(holder(C), deck) :- card(C)),
               poss(swap(C1, C2, _), holder(C1) = deck),
               causes_val(swap(C1, _, K), holder(C1), hand(K), true) ]).

main :-
    format("~w~t~36|~w~n", [case, seconds]),
    card_clauses(Cs),
    timed(domain_from_clauses(cards, Cs, D), T1),
    report('cards: load (291,720 actions)', T1),
    initial_state(D, S),
    A = swap(c(hearts, 12), c(spades, 1), 107),
    timed(( action_possible(D, A, S), state_after(D, A, S, _) ), T2),
    report('cards: first use of one action', T2),
    timed(findall(x, action_possible(D, swap(c(clubs, 1), _, _), S), Xs), T3),
    length(Xs, N),
    format(atom(Case3), 'cards: enumerate ~D actions', [N]),
    report(Case3, T3),
    domain_unload(D),
    (   absolute_file_name('domains/moving_blocks.pl', File,
                           [access(read), file_errors(fail)])
    ->  timed(domain_load(File, B), T4),
        report('moving_blocks: load', T4),
        initial_state(B, SB),
        timed(findall(M, action_possible(B, M, SB), _), T5),
        report('moving_blocks: compile 25 actions', T5),
        domain_unload(B)
    ;   true
    ).

timed(Goal, T) :-
    garbage_collect,
    get_time(T0),
    once(Goal),
    get_time(T1),
    T is T1 - T0.

report(Case, T) :-
    format("~w~t~36|~3f~n", [Case, T]).
