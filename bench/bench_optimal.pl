/*  Benchmark of the optimal planner over 10^2 .. 10^6 columns.

    swipl -p library=prolog bench/bench_optimal.pl [--max 1000000]
                                                   [--cases destroy,allzero]
    swipl -p library=prolog bench/bench_optimal.pl --refusals 300 [--seed 1]
                                                   [--scale scales/fine.json]

    Each size runs in a process of its own (so that its peak memory is
    its own) and prints one row: the CPU seconds of optimal_plan/6 alone
    (planning, not the replay or the world), the moves, the method, and
    the growth of the process's peak resident memory during planning
    (VmHWM of /proc/self/status), in all and per column.  Cases:

      permutation  random counts 0..12 observed, the goal a random
                   permutation of the observed qualities (seeded)
      absorbing    every column seen large, goal small (blocks must be
                   destroyed at the top of one column)
      closest      random qualities seen, the goal one quality higher:
                   the believed blocks cannot reach it, the closest
                   situation (qgolog_blocks_optimal_types)
      random       random qualities seen, random goal qualities: the
                   method that answers is printed (`refused` when no
                   proof applies beyond 64 columns)
      destroy      random qualities large or medium seen, goal zero
                   (seeded): unreachable, blocks must be destroyed at
                   the top of a column; the closest situation
                   (qgolog_blocks_optimal_destroy)
      allzero      every column seen large, goal zero: all but one
                   column give 11 blocks each to one that absorbs them
      relay        6 columns seen zero, the others large, medium or
                   small (seeded), goal zero: one column fails on a tie
                   from below (qgolog_blocks_optimal_relay)

    --refusals N draws N seeded scenarios of 65-200 columns (beyond the
    per-column methods' 64) per family and prints, per family, how many
    the optimal planner refuses, the methods that answered and the
    largest CPU seconds of one plan (on the paper's scale, or the scale
    of --scale FILE).  Families:

      subsets      random subsets of the qualities seen and as goals
      goal_zero    the qualities seen drawn with random weights (0-10
                   per quality, so lopsided mixes too), every goal zero
      goal_one     seen as goal_zero, every goal one random quality
      mixed        seen and goals both drawn with random weights

    Figures, not assertions.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(random)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(main)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/optimal)).

opt_type(max,  max,  integer).
opt_type(case, case, atom).
opt_type(size, size, integer).
opt_type(cases, cases, atom).
opt_type(refusals, refusals, integer).
opt_type(seed, seed, integer).
opt_type(scale, scale, file).

main(Argv) :-
    argv_options(Argv, _, Options, []),
    (   option(size(N), Options)
    ->  option(case(Case), Options, permutation),
        one_row(Case, N)
    ;   option(refusals(Count), Options)
    ->  option(seed(Seed), Options, 1),
        (   option(scale(File), Options)
        ->  scale_from_file(File, Scale)
        ;   paper_scale(Scale)
        ),
        refusal_sweep(Scale, Count, Seed)
    ;   option(max(Max), Options, 1_000_000),
        format("~w~t~13|~w~t~23|~w~t~33|~w~t~45|~w~t~57|~w~t~71|~w~n",
               [case, columns, 'plan s', moves, method, 'peak MB', 'bytes/col']),
        (   option(cases(CasesText), Options)
        ->  atomic_list_concat(Cases, ',', CasesText)
        ;   Cases = [permutation, absorbing, closest, random, destroy, allzero,
                     relay]
        ),
        forall(( member(Case, Cases),
                 member(N, [100, 1000, 10000, 100000, 1000000]),
                 N =< Max ),
               child_row(Case, N))
    ).

child_row(Case, N) :-
    source_file(user:main(_), File),
    process_create(path(swipl),
                   ['-p', 'library=prolog', File, '--case', Case, '--size', N],
                   [stdout(pipe(Out)), process(Pid)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(Pid, _),
    format("~s", [Text]),
    flush_output.

one_row(Case, N) :-
    paper_scale(Scale),
    case_input(Case, Scale, N, Observed, Goal),
    garbage_collect,
    peak_rss(Peak0),
    statistics(cputime, T0),
    catch(optimal_plan(Scale, Observed, Goal, Plan, _, Method),
          error(qgolog(optimal_limit(_, _, _)), _),
          ( Plan = [], Method = refused )),
    statistics(cputime, T1),
    peak_rss(Peak1),
    Time is T1 - T0,
    length(Plan, Moves),
    Bytes is max(0, Peak1 - Peak0),
    MB is Bytes / 1.0e6,
    PerColumn is Bytes / N,
    format("~w~t~13|~D~t~23|~3f~t~33|~D~t~45|~w~t~57|~1f~t~71|~0f~n",
           [Case, N, Time, Moves, Method, MB, PerColumn]).

case_input(permutation, Scale, N, Observed, Goal) :-
    set_random(seed(N)),
    length(Counts, N),
    maplist([C]>>random_between(0, 12, C), Counts),
    maplist(count_quality(Scale), Counts, Observed),
    random_permutation(Observed, Goal).
case_input(absorbing, _, N, Observed, Goal) :-
    length(Observed, N),
    maplist(=(large), Observed),
    length(Goal, N),
    maplist(=(small), Goal).
case_input(random, Scale, N, Observed, Goal) :-
    set_random(seed(N)),
    scale_quality_names(Scale, Names),
    length(Observed, N),
    maplist({Names}/[Q]>>random_member(Q, Names), Observed),
    length(Goal, N),
    maplist({Names}/[Q]>>random_member(Q, Names), Goal).
case_input(destroy, _, N, Observed, Goal) :-
    set_random(seed(N)),
    length(Observed, N),
    maplist([Q]>>random_member(Q, [large, medium]), Observed),
    length(Goal, N),
    maplist(=(zero), Goal).
case_input(allzero, _, N, Observed, Goal) :-
    length(Observed, N),
    maplist(=(large), Observed),
    length(Goal, N),
    maplist(=(zero), Goal).
case_input(relay, _, N, Observed, Goal) :-
    set_random(seed(N)),
    N1 is N - 6,
    length(Others, N1),
    maplist([Q]>>random_member(Q, [large, medium, small]), Others),
    length(Zeros, 6),
    maplist(=(zero), Zeros),
    append(Others, Zeros, Observed),
    length(Goal, N),
    maplist(=(zero), Goal).
case_input(closest, Scale, N, Observed, Goal) :-
    set_random(seed(N)),
    scale_quality_names(Scale, Names),
    length(Observed, N),
    maplist({Names}/[Q]>>random_member(Q, Names), Observed),
    maplist(one_higher(Names), Observed, Goal).

one_higher(Names, Q, G) :-
    once(nth0(I, Names, Q)),
    length(Names, K),
    J is min(K - 1, I + 1),
    nth0(J, Names, G).

%   The peak resident memory of this process so far, in bytes.
peak_rss(Bytes) :-
    read_file_to_string('/proc/self/status', Text, []),
    split_string(Text, "\n", "", Lines),
    member(Line, Lines),
    string_concat("VmHWM:", Rest, Line),
    !,
    split_string(Rest, " \t", " \t", Parts),
    exclude(==(""), Parts, [KB|_]),
    number_string(K, KB),
    Bytes is K * 1024.

%   ---------------------------------------------------------------
%   Refusals beyond 64 columns
%   ---------------------------------------------------------------

refusal_sweep(Scale, Count, Seed0) :-
    format("~w~t~12|~w~t~22|~w~t~32|~w~t~44|~w~n",
           [family, scenarios, refused, 'max s', methods]),
    forall(member(Family, [subsets, goal_zero, goal_one, mixed]),
           family_row(Scale, Family, Count, Seed0)).

family_row(Scale, Family, Count, Seed0) :-
    findall(Method-Time,
            ( between(1, Count, K),
              Seed is Seed0 * 100000 + K,
              refusal_case(Family, Scale, Seed, Observed, Goal),
              timed_method(Scale, Observed, Goal, Method, Time) ),
            Rows),
    pairs_keys_values(Rows, Methods, Times),
    include(==(refused), Methods, Refused),
    length(Refused, NR),
    max_list(Times, MaxT),
    msort(Methods, Sorted),
    clumped(Sorted, Hist),
    format("~w~t~12|~D~t~22|~D~t~32|~3f~t~44|~w~n",
           [Family, Count, NR, MaxT, Hist]).

timed_method(Scale, Observed, Goal, Method, Time) :-
    statistics(cputime, T0),
    catch(optimal_plan(Scale, Observed, Goal, _, _, Method),
          error(qgolog(optimal_limit(_, _, _)), _),
          Method = refused),
    statistics(cputime, T1),
    Time is T1 - T0.

refusal_case(Family, Scale, Seed, Observed, Goal) :-
    set_random(seed(Seed)),
    scale_quality_names(Scale, Names),
    random_between(65, 200, N),
    length(Observed, N),
    length(Goal, N),
    family_qualities(Family, Names, Observed, Goal).

family_qualities(subsets, Names, Observed, Goal) :-
    nonempty_subset(Names, Seen),
    nonempty_subset(Names, Goals),
    maplist({Seen}/[Q]>>random_member(Q, Seen), Observed),
    maplist({Goals}/[Q]>>random_member(Q, Goals), Goal).
family_qualities(goal_zero, Names, Observed, Goal) :-
    weighted_qualities(Names, Observed),
    Names = [Zero|_],
    maplist(=(Zero), Goal).
family_qualities(goal_one, Names, Observed, Goal) :-
    weighted_qualities(Names, Observed),
    random_member(G, Names),
    maplist(=(G), Goal).
family_qualities(mixed, Names, Observed, Goal) :-
    weighted_qualities(Names, Observed),
    weighted_qualities(Names, Goal).

%   Qualities drawn with random weights 0-10 per quality (not all 0), so
%   that lopsided mixes (few zero columns, say) are drawn too.
weighted_qualities(Names, Qs) :-
    length(Names, NQ),
    length(Ws, NQ),
    maplist([W]>>random_between(0, 10, W), Ws),
    sum_list(Ws, Total),
    (   Total =:= 0
    ->  weighted_qualities(Names, Qs)
    ;   maplist(weighted_quality(Names, Ws, Total), Qs)
    ).

weighted_quality(Names, Ws, Total, Q) :-
    random_between(1, Total, R),
    weighted_pick(Names, Ws, R, Q).

weighted_pick([N|Ns], [W|Ws], R, Q) :-
    (   R =< W
    ->  Q = N
    ;   R1 is R - W,
        weighted_pick(Ns, Ws, R1, Q)
    ).

nonempty_subset(Names, Sub) :-
    include([_]>>random_between(0, 1, 1), Names, Sub0),
    (   Sub0 == []
    ->  nonempty_subset(Names, Sub)
    ;   Sub = Sub0
    ).
