/*  Benchmark of the paper's lexical-first planner (not a test).

        swipl -p library=prolog bench/bench_lexical.pl

    For 3, 5, 8 and 12 columns of seeded random observed qualities and
    goals on the paper's scale, the CPU time of the lexical planner
    (qgolog_blocks_lexical, everything included), of the optimal
    planner alone, and of the engine's
    search (`--planner engine`, only for 3 columns, where it finishes),
    with the situations each expanded: mean and worst per size.  Then
    the cases measured in issue 11.  Figures only; nothing is checked
    but that the lexical and engine plans agree.

    Worst cases:

        swipl -p library=prolog bench/bench_lexical.pl --sample=2000 --seed=1
        swipl -p library=prolog bench/bench_lexical.pl --multisets [--every=K]

    `--mostly-zero [--sample=120] [--limit=5]`: seeded cases of 6-12
    columns whose goals are mostly zero (the planner's hardest family:
    blocks destroyed on several columns in turn), each stopped after
    the limit in seconds; the slow ones with the optimal planner's time.

    `--all [--parts=2 --part=0|1]` plans every one of the 1,048,576
    (observed, goal) pairs of 5 columns once (about 40 minutes of CPU;
    two parts run in two processes), and times the ones above 30 ms
    again, the best of 5 runs.

    `--ratio [--columns=12] [--sample=40]` times the lexical and the
    optimal planner on seeded random cases (seed K: K's random pair)
    and prints each ratio and the worst.

    `--sample=N` times N seeded random (observed, goal) pairs of
    `--columns=C` (default 5) columns; `--multisets` every multiset of
    (observed, goal) column types of 5 columns on the paper's scale
    (15,504; the planner's work depends on the column order only through
    the lexical choice, so a multiset in sorted order stands for its
    arrangements for timing), or every K-th of them.  Both print the mean
    and maximum CPU time of lexical_plan/6 (target included), how many
    took more than 50 ms, and the 10 slowest cases (`--slow`: every case
    above 50 ms); then the cases above 25 ms (at least the 10 slowest)
    timed again, the best of 5 runs each, with their maximum and how
    many are still above 50 ms.
*/

:- initialization(main, main).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(time)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/blocks/lexical)).
:- use_module(library(qgolog/blocks/optimal)).
:- use_module(library(qgolog/blocks/search_planner)).

main :-
    current_prolog_flag(argv, Argv),
    Argv \== [],
    !,
    argv_options(Argv, _, Opts),
    paper_scale(Scale),
    worst_cases(Scale, Opts).
main :-
    paper_scale(Scale),
    scale_quality_names(Scale, Names),
    format("Random cases, paper scale (CPU seconds per plan):~n"),
    format("~w~t~9|~w~t~16|~w~t~29|~w~t~42|~w~t~55|~w~t~68|~w~n",
           [columns, cases, 'lex mean', 'lex max', 'opt mean', 'opt max',
            'lex nodes']),
    forall(member(N-Count, [3-10, 5-60, 8-20, 12-8]),
           bench_size(Scale, Names, N, Count)),
    bench_engine(Scale, Names),
    format("~nIssue 11 cases:~n"),
    forall(issue_case(Name, O, G), bench_case(Scale, Name, O, G)).

bench_size(Scale, Names, N, Count) :-
    set_random(seed(N)),
    length(Cases, Count),
    maplist(random_case(Names, N), Cases),
    maplist(time_case(Scale), Cases, Rows),
    aggregate_rows(Rows, LexMean, LexMax, OptMean, OptMax, NodesMean),
    format("~w~t~9|~w~t~16|~4f~t~29|~4f~t~42|~4f~t~55|~4f~t~68|~1f~n",
           [N, Count, LexMean, LexMax, OptMean, OptMax, NodesMean]).

%   The engine's search on a few 3-column cases (it is slow: seconds to
%   minutes per case).
bench_engine(Scale, Names) :-
    set_random(seed(3)),
    length(Cases, 5),
    maplist(random_case(Names, 3), Cases),
    maplist(time_engine(Scale), Cases, Engine),
    maplist(time_case(Scale), Cases, Rows),
    aggregate_rows(Rows, LexMean, _, _, _, _),
    sum_list(Engine, SE),
    max_list(Engine, EMax),
    EngineMean is SE / 5,
    format("3 columns, 5 cases: engine mean ~4f s, max ~4f s; lexical mean ~4f s; same plans~n",
           [EngineMean, EMax, LexMean]).

random_case(Names, N, O-G) :-
    length(O, N),
    length(G, N),
    maplist(random_quality(Names), O),
    maplist(random_quality(Names), G).

random_quality(Names, Q) :-
    random_member(Q, Names).

time_case(Scale, O-G, r(TL, TO, Nodes)) :-
    cpu(optimal_plan(Scale, O, G, _, _), TO),
    cpu(lexical_plan(Scale, O, G, _, _, Stats), TL),
    Nodes = Stats.nodes.

time_engine(Scale, O-G, T) :-
    cpu(search_plan(Scale, O, G, [max_nodes(10000000), closest_nodes(10000000)],
                    P, R, _), T),
    lexical_plan(Scale, O, G, P2, R2),
    (   P-R == P2-R2
    ->  true
    ;   format("engine and lexical plans differ on ~w ~w~n", [O, G])
    ).

aggregate_rows(Rows, LexMean, LexMax, OptMean, OptMax, NodesMean) :-
    length(Rows, N),
    findall(T, member(r(T, _, _), Rows), TLs),
    findall(T, member(r(_, T, _), Rows), TOs),
    findall(X, member(r(_, _, X), Rows), Ns),
    sum_list(TLs, SL), max_list(TLs, LexMax), LexMean is SL / N,
    sum_list(TOs, SO), max_list(TOs, OptMax), OptMean is SO / N,
    sum_list(Ns, SN), NodesMean is SN / N.

issue_case('6,7,6 -> Z,Z,S', [medium,medium,medium], [zero,zero,small]).
issue_case('3,11,1,5,11 -> Z,Z,M,S,S', [small,large,small,medium,large],
           [zero,zero,medium,small,small]).
issue_case('12 x 6 -> Z x 11, S', O, G) :-
    length(O, 12),
    maplist(=(medium), O),
    length(G0, 11),
    maplist(=(zero), G0),
    append(G0, [small], G).

bench_case(Scale, Name, O, G) :-
    cpu(optimal_plan(Scale, O, G, _, _), TO),
    cpu(lexical_plan(Scale, O, G, P, R, Stats), TL),
    length(P, L),
    format("~w~t~28|~w moves, reached ~w, closeness ~w: lexical ~4f s (~w nodes), optimal ~4f s~n",
           [Name, L, R, Stats.closeness, TL, Stats.nodes, TO]).

cpu(Goal, T) :-
    statistics(cputime, T0),
    once(Goal),
    statistics(cputime, T1),
    T is T1 - T0.

%   ---------------------------------------------------------------
%   Worst cases: a large sample or every multiset
%   ---------------------------------------------------------------

worst_cases(Scale, Opts) :-
    option(mostly_zero(true), Opts),
    !,
    option(sample(Count), Opts, 120),
    option(limit(Limit), Opts, 5),
    mostly_zero_cases(Scale, Count, Limit).
worst_cases(Scale, Opts) :-
    option(all(true), Opts),
    !,
    option(part(Part), Opts, 0),
    option(parts(Parts), Opts, 1),
    every_pair(Scale, Part, Parts).
worst_cases(Scale, Opts) :-
    option(ratio(true), Opts),
    !,
    scale_quality_names(Scale, Names),
    option(sample(Count), Opts, 40),
    option(columns(N), Opts, 12),
    lexical_context(Scale, _),
    format("lexical / optimal CPU per case, ~w columns, seeds 1-~w:~n", [N, Count]),
    findall(R-Seed, ( between(1, Count, Seed),
                      ratio_case(Scale, Names, N, Seed, R) ), Rs),
    msort(Rs, Sorted),
    reverse(Sorted, [Worst-WSeed|_]),
    aggregate_all(count, ( member(R, Rs), R = X-_, X > 10 ), Over),
    format("worst ~1fx (seed ~w); ~w of ~w cases above 10x~n",
           [Worst, WSeed, Over, Count]).
worst_cases(Scale, Opts) :-
    scale_quality_names(Scale, Names),
    (   option(multisets(true), Opts)
    ->  option(every(Every), Opts, 1),
        findall(O-G, multiset_case(Names, 5, O, G), All),
        every_kth(All, Every, Cases),
        What = multisets
    ;   option(sample(Count), Opts, 300),
        option(seed(Seed), Opts, 1),
        option(columns(N), Opts, 5),
        set_random(seed(Seed)),
        length(Cases, Count),
        maplist(random_case(Names, N), Cases),
        What = sample(Seed)
    ),
    length(Cases, NC),
    format("~w: ~D cases~n", [What, NC]),
    maplist(time_lexical(Scale), Cases, Rows),
    findall(T, member(T-_, Rows), Ts),
    sum_list(Ts, Sum),
    max_list(Ts, Max),
    Mean is Sum / NC,
    aggregate_all(count, ( member(T, Ts), T > 0.05 ), Over),
    format("lexical_plan CPU: total ~3f s, mean ~4f s, max ~4f s; ~D above 50 ms~n",
           [Sum, Mean, Max, Over]),
    aggregate_all(count, ( member(_-c(_, _, _, _, St), Rows),
                           St.target == optimal ), ByOptimal),
    aggregate_all(count, ( member(_-c(_, _, _, false, _), Rows) ), Unreached),
    format("~D goals unreachable; target from the optimal planner in ~D cases~n",
           [Unreached, ByOptimal]),
    msort(Rows, Sorted),
    reverse(Sorted, Desc),
    (   option(slow(true), Opts)
    ->  include([T-_]>>(T > 0.05), Desc, Worst)
    ;   length(Worst, 10),
        (   append(Worst, _, Desc) -> true ; Worst = Desc )
    ),
    format("slowest:~n"),
    forall(member(T-c(O, G, L, R, St), Worst),
           format("  ~4f s  ~w -> ~w  ~w moves, reached ~w, ~w~n",
                  [T, O, G, L, R, St])),
    retimed_slowest(Scale, Desc).

%   retimed_slowest(+Scale, +Desc): the cases that took more than 25 ms
%   once (at least the 10 slowest) timed again, the best of 5 runs each:
%   a single run also counts the machine's hiccups (another process, a
%   garbage collection of the bench's own rows).
retimed_slowest(Scale, Desc) :-
    include([T-_]>>(T > 0.025), Desc, Over25),
    length(Top10, 10),
    (   append(Top10, _, Desc) -> true ; Top10 = Desc ),
    (   length(Over25, N25), N25 > 10 -> Again = Over25 ; Again = Top10 ),
    findall(B-(O-G), ( member(_-c(O, G, _, _, _), Again),
                       best_of(5, lexical_plan(Scale, O, G, _, _), B) ), Bs),
    msort(Bs, Sorted),
    reverse(Sorted, [BMax-(OM-GM)|_]),
    aggregate_all(count, ( member(B-_, Bs), B > 0.05 ), Over),
    length(Bs, NB),
    format("the ~D slowest timed again, best of 5: max ~4f s (~w -> ~w); ~D above 50 ms~n",
           [NB, BMax, OM, GM, Over]).

best_of(K, Goal, Best) :-
    findall(T, ( between(1, K, _), garbage_collect, cpu(Goal, T) ), Ts),
    min_list(Ts, Best).

%   mostly_zero_cases(+Scale, +Count, +Limit): Count seeded cases of 6-12
%   columns seen zero, small, medium or large (uniform) with goals zero
%   (3 in 4) or small: where the closest plans destroy blocks at the top
%   of several columns.  Each is planned with a limit of Limit seconds
%   (wall); prints the cases above 0.1 s with the optimal planner's time
%   (or its refusal), and how many were above 0.1 s and stopped.
mostly_zero_cases(Scale, Count, Limit) :-
    lexical_context(Scale, _),
    format("goals mostly zero, 6-12 columns, ~w seeded cases, ~w s each at most:~n",
           [Count, Limit]),
    findall(T-Stopped,
            ( between(1, Count, Seed),
              mostly_zero_case(Seed, N, O, G),
              cpu(catch(call_with_time_limit(Limit,
                                             lexical_plan(Scale, O, G, P, _)),
                        time_limit_exceeded, true), T),
              (   var(P) -> Stopped = true, Note = ' (stopped)'
              ;   Stopped = false, Note = ''
              ),
              (   T > 0.1
              ->  cpu(catch(optimal_plan(Scale, O, G, _, _, M),
                            error(qgolog(optimal_limit(_, _, _)), _),
                            M = refused), TO),
                  format("  seed ~w (~w columns): lexical ~3f s~w, optimal ~4f s (~w)~n",
                         [Seed, N, T, Note, TO, M])
              ;   true
              ) ),
            Rows),
    aggregate_all(count, ( member(T-_, Rows), T > 0.1 ), Over),
    aggregate_all(count, member(_-true, Rows), Stops),
    format("~w above 0.1 s, ~w stopped at ~w s~n", [Over, Stops, Limit]).

mostly_zero_case(Seed, N, O, G) :-
    set_random(seed(Seed)),
    random_between(6, 12, N),
    length(O, N),
    length(G, N),
    maplist(random_member_of([large, medium, small, zero]), O),
    maplist(random_member_of([zero, zero, zero, small]), G).

random_member_of(List, X) :-
    random_member(X, List).

%   every_pair(+Scale, +Part, +Parts): every (observed, goal) pair of 5
%   columns on the paper's scale (4^10 = 1,048,576, the I-th with I mod
%   Parts = Part), each planned once: the mean and maximum CPU time, how
%   many took more than 30 and 50 ms, and those above 30 ms timed again,
%   the best of 5 runs each.  The whole sweep takes about 40 minutes of
%   CPU; `--parts=2` and `--part=0`, `--part=1` in two processes split
%   it over two cores.
every_pair(Scale, Part, Parts) :-
    scale_quality_names(Scale, Names),
    lexical_context(Scale, _),
    lexical_plan(Scale, [zero], [zero], _, _),
    State = acc(0, 0.0, 0.0, []),
    forall(( between(0, 1048575, I), I mod Parts =:= Part ),
           ( pair_of_index(I, Names, O, G),
             cpu(lexical_plan(Scale, O, G, _, _), T),
             count_pair(State, T, O-G) )),
    State = acc(N, Sum, Max, Slow),
    Mean is Sum / max(N, 1),
    length(Slow, NS),
    aggregate_all(count, ( member(T-_, Slow), T > 0.05 ), Over),
    format("every pair, part ~w of ~w: ~D pairs, mean ~5f s, max ~4f s (one run each); ~D above 30 ms, ~D above 50 ms~n",
           [Part, Parts, N, Mean, Max, NS, Over]),
    findall(B-(O-G), ( member(_-(O-G), Slow),
                       best_of(5, lexical_plan(Scale, O, G, _, _), B) ), Bs),
    (   Bs == []
    ->  true
    ;   msort(Bs, Sorted),
        reverse(Sorted, [BMax-(OM-GM)|_]),
        aggregate_all(count, ( member(B-_, Bs), B > 0.05 ), Over5),
        format("those above 30 ms again, best of 5: max ~4f s (~w -> ~w); ~D above 50 ms~n",
               [BMax, OM, GM, Over5])
    ).

count_pair(State, T, Pair) :-
    State = acc(N0, Sum0, Max0, Slow0),
    N is N0 + 1,
    Sum is Sum0 + T,
    Max is max(Max0, T),
    (   T > 0.03
    ->  Slow = [T-Pair|Slow0]
    ;   Slow = Slow0
    ),
    nb_setarg(1, State, N),
    nb_setarg(2, State, Sum),
    nb_setarg(3, State, Max),
    nb_setarg(4, State, Slow).

%   The I-th pair: I's ten digits in base 4 (least significant first)
%   are the observed qualities, then the goal's.
pair_of_index(I, Names, O, G) :-
    length(Ds, 10),
    foldl(base4_digit, Ds, I, _),
    length(OD, 5),
    append(OD, GD, Ds),
    maplist(quality_of_digit(Names), OD, O),
    maplist(quality_of_digit(Names), GD, G).

base4_digit(D, I0, I) :-
    D is I0 mod 4,
    I is I0 // 4.

quality_of_digit(Names, D, Q) :-
    nth0(D, Names, Q).

%   ratio_case(+Scale, +Names, +N, +Seed, -Ratio): one seeded case of N
%   uniform qualities, the lexical planner's CPU time over the optimal
%   planner's (at least 0.5 ms).
ratio_case(Scale, Names, N, Seed, Ratio) :-
    set_random(seed(Seed)),
    random_case(Names, N, O-G),
    garbage_collect,
    cpu(lexical_plan(Scale, O, G, P, R, St), TL),
    garbage_collect,
    cpu(optimal_plan(Scale, O, G, P2, _, M), TO),
    length(P, L),
    length(P2, L2),
    Ratio is TL / max(TO, 0.0005),
    format("  seed ~w: lexical ~4f s (~w nodes), optimal ~4f s (~w), ~1fx; ~w/~w moves, reached ~w~n",
           [Seed, TL, St.nodes, TO, M, Ratio, L, L2, R]).

time_lexical(Scale, O-G, T-c(O, G, L, R, St)) :-
    garbage_collect,
    cpu(lexical_plan(Scale, O, G, P, R, St0), T),
    length(P, L),
    del_dict(closeness, St0, _, St1),
    St = St1.put(closeness, St0.closeness).

multiset_case(Names, N, O, G) :-
    findall(Ob-Go, ( member(Ob, Names), member(Go, Names) ), Types0),
    msort(Types0, Types),
    type_multiset(N, Types, Key),
    pairs_keys_values(Key, O, G).

type_multiset(0, _, Key) :-
    !,
    Key = [].
type_multiset(K, [T|Ts], Key) :-
    (   Key = [T|Key1],
        K1 is K - 1,
        type_multiset(K1, [T|Ts], Key1)
    ;   type_multiset(K, Ts, Key)
    ).

every_kth(All, K, Some) :-
    findall(X, ( nth0(I, All, X), I mod K =:= 0 ), Some).
