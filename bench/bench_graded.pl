/*  Benchmark of graded declarations (not a test).

        swipl -p library=prolog bench/bench_graded.pl

    1. Generating and loading the laws of 100 graded quantities on a
       100-quality scale, for each belief model: a domain of 100 columns
       c(1..100) with move(X,Y) (-1 on X, +1 on Y) and every column seen
       as the 50th quality, written (a) as one quantity family
       graded(h(C), ...) :- col(C), (b) as 100 declarations graded(h(I),
       ...) each with its own effects (100 times the laws to generate).
       The scale: zero {0} and 99 qualities of width 2 (top count 198),
       fit for every model.  Figures: CPU seconds of domain_from_clauses/3
       (expansion + loading: 100 x 100 degree fluents and their initial
       values), and of the first use of one action (its 2 x 102 laws,
       (b): its 2 x 102 of 20,400, compiled) and of a second action.
    2. The paper's Table 3 through domains/moving_blocks_graded.pl and
       domains/moving_blocks.pl: CPU seconds of `qgolog run FILE` in
       process (qgolog_main/2, output to a string), loading included;
       the best and the median of 5 runs.

    CPU time (statistics(cputime)), not wall time: the machine is shared.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/domain)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/qbelief/graded)).
:- use_module(library(qgolog/cli/qgolog)).

:- initialization(main, main).

main :-
    format("1. 100 graded quantities on a 100-quality scale (CPU s)~n"),
    format("~w~t~14|~w~t~26|~w~t~38|~w~t~52|~w~n",
           [model, declared, load, 'first action', 'second action']),
    forall(( member(Model, [paper, interval, probability]),
             member(Shape, [family, separate]) ),
           bench_load(Model, Shape)),
    nl,
    format("2. The paper's Table 3 through qgolog run (CPU s, loading included)~n"),
    format("~w~t~34|~w~t~44|~w~n", [domain, best, median]),
    forall(member(F, ['domains/moving_blocks.pl',
                      'domains/moving_blocks_graded.pl']),
           bench_run(F)).

                 /*******************************
                 *    1. GENERATION, LOADING    *
                 *******************************/

scale_spec(scale([q(zero, 0, 0)|Qs])) :-
    findall(q(Name, Lo, Hi),
            ( between(1, 99, I),
              format(atom(Name), 'q~w', [I]),
              Lo is 2*I - 1,
              Hi is 2*I ),
            Qs).

domain_clauses(Model, Shape, Clauses) :-
    scale_spec(Spec),
    Common = [ graded_model(Model),
               (col(N) :- between(1, 100, N)),
               (prim_action(move(X, Y)) :- col(X), col(Y)),
               poss(move(X1, Y1), and(neg(X1 = Y1), neg(believed(h(X1), zero)))) ],
    (   Shape == family
    ->  Graded = [ (graded(h(C), Spec) :- col(C)),
                   graded_effect(move(X2, _), h(X2), -1),
                   graded_effect(move(_, Y2), h(Y2), +1),
                   (graded_initially(h(C2), q50) :- col(C2)) ]
    ;   findall(G,
                ( between(1, 100, I),
                  (   G = graded(h(I), Spec)
                  ;   G = graded_effect(move(I, _), h(I), -1)
                  ;   G = graded_effect(move(_, I), h(I), +1)
                  ;   G = graded_initially(h(I), q50)
                  ) ),
                Graded)
    ),
    append(Common, Graded, Clauses).

bench_load(Model, Shape) :-
    domain_clauses(Model, Shape, Cs),
    cpu(domain_from_clauses(bench, Cs, D), T1),
    initial_state(D, S0),
    cpu(state_after(D, move(1, 2), S0, S1), T2),
    cpu(state_after(D, move(3, 4), S1, _), T3),
    domain_unload(D),
    format("~w~t~14|~w~t~26|~3f~t~38|~3f~t~52|~3f~n",
           [Model, Shape, T1, T2, T3]).

                 /*******************************
                 *        2. TABLE 3 RUN        *
                 *******************************/

bench_run(Rel) :-
    source_file(main, Me),
    file_directory_name(Me, Dir),
    directory_file_path(Dir, '..', Top),
    directory_file_path(Top, Rel, File0),
    absolute_file_name(File0, File, [access(read)]),
    numlist(1, 5, Is),
    maplist(run_once(File), Is, Ts),
    min_list(Ts, Best),
    msort(Ts, Sorted),
    nth1(3, Sorted, Median),
    format("~w~t~34|~3f~t~44|~3f~n", [Rel, Best, Median]).

run_once(File, _, T) :-
    cpu(with_output_to(string(Out), qgolog_main([run, File], Status)), T),
    (   Status == 0,
        sub_string(Out, 0, _, _, "move(1,2)\nmove(1,3)\nmove(1,3)\n")
    ->  true
    ;   format(user_error, "unexpected run of ~w: ~w ~w~n", [File, Status, Out])
    ).

cpu(Goal, T) :-
    garbage_collect,
    statistics(cputime, T0),
    once(Goal),
    statistics(cputime, T1),
    T is T1 - T0.
