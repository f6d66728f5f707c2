:- module(qgolog_experiment_count,
          [ plan_counts/4,              % +Boxes, +Goals, +Plan, -Counts
            plan_counts_brute/4,        % +Boxes, +Goals, +Plan, -Counts
            counts_sum/3,               % +Counts1, +Counts2, -Counts
            config_counts/4,            % +Final, +Goals, +Failed, -Counts
            box_sums/2,                 % +Boxes, -Sums
            sums_between/4,             % +Sums, +Low, +High, -Count
            box_size/2                  % +Boxes, -Size
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Exact counts of an open-loop plan over all true configurations

An open-loop plan depends only on what the robot saw (a quality per
column) and the goal, so one plan serves every true configuration in the
*box* of the observation: column i's true count runs over the interval
`L_i-H_i` of its observed quality.  This module counts, over that box,
the configurations in which the plan (run with qgolog_blocks_world's semantics:
a move from a truly empty column fails, nothing moves) ends with every
column in its goal interval, each column in it, and at least one move
failed.

**Factoring.**  Let T_i be the number of moves taking from column i.  A
column whose true count is at least T_i never fails a take, whatever the
others do (before its k-th take it holds at least n - (k-1) >= 1 blocks),
so its exact count does not change the run: every n >= T_i behaves like
n = T_i, and its final count is n + (F_i - T_i), F_i the final count of
the run with n = T_i.  So each column is either *robust* (the class
`max(L_i,T_i)..H_i`, one run for the whole class) or a concrete count
below T_i; the runs enumerate only these classes, usually one or two per
plan, and the achieving counts of a robust column are an interval
intersection.  plan_counts_brute/4 runs every configuration with
qgolog_blocks_world:execute_plan/4; the tests check that both agree.

Counts is the term

    counts(Pairs, All, Columns, Failed, FailedMoves)

Pairs the size of the box, All the configurations with every column in
its goal, Columns one such count per column, Failed those with at least
one failed move, FailedMoves the sum of failed moves.

    ?- plan_counts([5-8, 1-4], [1-4, 5-8], [move(1,2), move(1,2), move(1,2)], C).
    C = counts(16, 9, [12, 12], 0, 0).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(pairs)).
:- use_module(library(aggregate)).
:- use_module(library(qgolog/blocks/world)).

%!  plan_counts(+Boxes:list, +Goals:list, +Plan:list, -Counts) is det.
%
%   Boxes and Goals are lists `Low-High`, one per column (true counts
%   possible; goal interval), Plan a list of move(From, To), columns
%   from 1.  Counts by factoring (module documentation).

plan_counts(Boxes, Goals, Plan, Counts) :-
    length(Boxes, N),
    length(Takes0, N),
    maplist(=(0), Takes0),
    foldl(count_take, Plan, Takes0, Takes),
    maplist(column_choices, Boxes, Takes, Choices),
    length(Zeros, N),
    maplist(=(0), Zeros),
    Counts0 = counts(0, 0, Zeros, 0, 0),
    findall(C, choice_counts(Choices, Goals, Plan, C), Cs),
    foldl(counts_sum, Cs, Counts0, Counts).

count_take(move(X, _), Ts0, Ts) :-
    nth1(X, Ts0, T0, Rest),
    T is T0 + 1,
    nth1(X, Ts, T, Rest).

%   The classes of true counts of one column: r(Low, High, Takes) for
%   the robust ones (count >= takes), c(N) for each count below the takes.
column_choices(L-H, T, Choices) :-
    RL is max(L, T),
    CH is min(H, T - 1),
    (   RL =< H
    ->  Choices = [r(RL, H, T)|Cs]
    ;   Choices = Cs
    ),
    (   CH >= L
    ->  numlist(L, CH, Ns),
        maplist([X, c(X)]>>true, Ns, Cs)
    ;   Cs = []
    ).

choice_counts(Choices, Goals, Plan, Counts) :-
    maplist(member, Picked, Choices),
    maplist(representative, Picked, Counts0),
    run_plan(Plan, Counts0, Finals, 0, Failed),
    maplist(class_figures, Picked, Finals, Goals, Figures),
    pairs_keys_values(Figures, Weights, Hits),
    foldl([X, P0, P]>>(P is P0 * X), Weights, 1, W),
    foldl([X, P0, P]>>(P is P0 * X), Hits, 1, All),
    maplist({W}/[A, Wi, Ci]>>(Ci is A * (W // Wi)), Hits, Weights, Columns),
    (   Failed > 0
    ->  FailedW = W
    ;   FailedW = 0
    ),
    FailedMoves is Failed * W,
    Counts = counts(W, All, Columns, FailedW, FailedMoves).

representative(r(_, _, T), T).
representative(c(N), N).

%   Weight-Hits: configurations in the class, those ending in the goal.
class_figures(r(RL, RH, T), F, GL-GH, W-Hits) :-
    W is RH - RL + 1,
    Shift is F - T,
    Lo is max(RL, GL - Shift),
    Hi is min(RH, GH - Shift),
    Hits is max(0, Hi - Lo + 1).
class_figures(c(_), F, GL-GH, 1-Hits) :-
    (   F >= GL, F =< GH
    ->  Hits = 1
    ;   Hits = 0
    ).

%   The world's semantics (qgolog_blocks_world:execute_plan/4), without checks.
run_plan([], Counts, Counts, Failed, Failed).
run_plan([move(X, Y)|Moves], Counts0, Counts, F0, F) :-
    nth1(X, Counts0, S),
    (   S =:= 0
    ->  F1 is F0 + 1,
        Counts1 = Counts0
    ;   S1 is S - 1,
        nth1(X, Counts0, _, Rest0),
        nth1(X, CountsA, S1, Rest0),
        nth1(Y, CountsA, T, Rest1),
        T1 is T + 1,
        nth1(Y, Counts1, T1, Rest1),
        F1 = F0
    ),
    run_plan(Moves, Counts1, Counts, F1, F).

%!  plan_counts_brute(+Boxes:list, +Goals:list, +Plan:list, -Counts) is det.
%
%   The same counts as plan_counts/4, by running Plan on every true
%   configuration of the box with qgolog_blocks_world:execute_plan/4.

plan_counts_brute(Boxes, Goals, Plan, Counts) :-
    length(Boxes, N),
    length(Zeros, N),
    maplist(=(0), Zeros),
    findall(C, brute_counts(Boxes, Goals, Plan, C), Cs),
    foldl(counts_sum, Cs, counts(0, 0, Zeros, 0, 0), Counts).

brute_counts(Boxes, Goals, Plan, Counts) :-
    maplist([L-H, X]>>between(L, H, X), Boxes, Initial),
    execute_plan(Initial, Plan, Final, Failed),
    config_counts(Final, Goals, Failed, Counts).

%!  config_counts(+Final:list(integer), +Goals:list(pair), +Failed:integer,
%!                -Counts) is det.
%
%   The counts of one run of one true configuration: it ended in Final
%   with Failed failed moves; Goals are the goal intervals Low-High.

config_counts(Final, Goals, Failed, counts(1, All, Columns, FailedW, Failed)) :-
    maplist([F, GL-GH, B]>>(F >= GL, F =< GH -> B = 1 ; B = 0),
            Final, Goals, Columns),
    (   memberchk(0, Columns)
    ->  All = 0
    ;   All = 1
    ),
    (   Failed > 0
    ->  FailedW = 1
    ;   FailedW = 0
    ).

%!  counts_sum(+Counts1, +Counts2, -Counts) is det.
%
%   Add two counts terms, figure by figure.

counts_sum(counts(P1, A1, C1, F1, M1), counts(P2, A2, C2, F2, M2),
           counts(P, A, C, F, M)) :-
    P is P1 + P2,
    A is A1 + A2,
    maplist([X, Y, Z]>>(Z is X + Y), C1, C2, C),
    F is F1 + F2,
    M is M1 + M2.

%!  box_size(+Boxes:list, -Size:integer) is det.

box_size(Boxes, Size) :-
    foldl([L-H, S0, S]>>(S is S0 * (H - L + 1)), Boxes, 1, Size).

%!  box_sums(+Boxes:list, -Sums) is det.
%
%   Sums describes how many configurations of the box have each total
%   number of blocks: `sums(Min, Prefix)` with Prefix a term whose
%   argument K holds the configurations with total below Min + K.

box_sums(Boxes, sums(Min, Prefix)) :-
    foldl(add_column_sum, Boxes, 0-[1], Min-Dist),
    foldl([X, S0-Ps0, S-[S|Ps0]]>>(S is S0 + X), Dist, 0-[0], _-RevPs),
    reverse(RevPs, Ps),
    Prefix =.. [p|Ps].

%   Convolve the distribution of totals (from Min0) with L..H.
add_column_sum(L-H, Min0-Dist0, Min-Dist) :-
    Min is Min0 + L,
    W is H - L + 1,
    length(Dist0, N0),
    N is N0 + W - 2,
    numlist(0, N, Ks),
    Dist0T =.. [d|Dist0],
    maplist(window_sum(Dist0T, N0, W), Ks, Dist).

window_sum(D, N0, W, K, S) :-
    Lo is max(0, K - W + 1),
    Hi is min(N0 - 1, K),
    aggregate_all(sum(X), (between(Lo, Hi, I), I1 is I + 1, arg(I1, D, X)), S).

%!  sums_between(+Sums, +Low:integer, +High:integer, -Count:integer) is det.
%
%   Count is the number of configurations of the box (box_sums/2) whose
%   total lies in Low..High.

sums_between(sums(Min, Prefix), Low, High, Count) :-
    functor(Prefix, _, Len),
    Top is Min + Len - 2,
    Lo is max(Low, Min),
    Hi is min(High, Top),
    (   Lo > Hi
    ->  Count = 0
    ;   A is Lo - Min + 1,
        B is Hi - Min + 2,
        arg(A, Prefix, PA),
        arg(B, Prefix, PB),
        Count is PB - PA
    ).
