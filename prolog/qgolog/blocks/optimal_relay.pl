:- module(qgolog_blocks_optimal_relay,
          [ relay_plan/5                % +Scale, +Observed, +Goal, -Plan, -Key
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Every goal zero, a last column ending on a tie from below

A family that the destroying method (qgolog_blocks_optimal_destroy)
bounds but cannot meet: on the paper scale's shape (four qualities,
granularity 4, positions 0..12), every goal zero, too few columns seen
zero to take the blocks of the last absorbing column, and the best
closeness asks the one failing column to end on a tie *from below*.
Its plans need a *relay*: a column that has come down to 1 takes two
blocks back and gives them on, which no one-turn word does.  This
module proves the minimum and builds a plan of that length, in time
linear in the columns.

**Notation.**  A column seen nonzero starts at s = 4, 8 or 12 and a
column seen zero at 0.  The goal test (degree of zero > 0.5) holds at
positions 0 and 1 only.  A take needs a main belief other than zero, so
a column coming down stops at 1 (position 2, a tie, keeps the main
belief it came with); a column at 1 (main zero) must get 2 puts (to 3,
small) before it can take, a column at 0 must get 3.  Blocks are
destroyed only by puts absorbed at the top, 12.  Let z be the columns
seen zero, n the others, T = sum over the nonzero columns of (s - 1).

**Closeness.**  Suppose T > 11 + z.  Then a plan that destroys nothing
keeps the sum of positions at T + n > 11 + z + n, more than one failing
column at 12 and all others at 1 can hold: so every plan with at most
one failing column destroys blocks.  Let X be the column of the last
absorbed put (time t, X at 12 then), W the columns other than X and
the failing column Y (if any).  From t on no block is destroyed, so the
sum of end positions is the sum at t, at least 12 + (nonzero columns of
W, at >= 1) + (Y's position at t).  If every column reached the goal
(all ends <= 1) this gives z >= 11.  With one failing column Y, the
same count gives Y's end e >= 12 - z, whether Y = X or not (X seen
zero gives e >= 13 - z), with equality only when X was seen nonzero, at
t every other column is at its lowest (1, or 0 if seen zero), and in
the end every column but Y is at 1.  So for z =< 10 the
least closeness has one failing column, whose main belief is the best
one at a position >= 12 - z.  When 12 - z is a tie (z = 2, 6, 10: 10,
6, 2) that belief is the lower quality, reached only from below, at e =
12 - z exactly: the bound is k(1, D, _) with D = (10 - z) / 4, and the
tight case above holds.

**Length, Y = X.**  X's last letter is a put (a tie from below), made
after t by a take of some column C of W.  C is at 1 or 0 at t with
main zero and ends at 1, so it gets at least 2 puts (3) and makes at
least 2 takes after t.  X goes from 12 to e = 12 - z with q >= 1 puts
after t, so it makes z + q >= z + 1 takes after t.  Before t every
nonzero column of W has come down to 1: at least s - 1 takes.  So L >=
T - (s_X - 1) + z + 3, least for X a column with the largest s.
**Length, Y \= X.**  X comes down from 12 to 1 after t: 11 takes; the
nonzero columns of W and Y (at 1 at t) take at least s - 1 before t.  So
L >= T - (s_X - 1) + 11.  Every plan of the closeness bound has L >= T
- (s_max - 1) + min(z + 3, 11).

**The plan meets it.**  X is the first column with the largest start,
C the first other nonzero column.  Every nonzero column but X gives its
s - 1 blocks to X, in column order (X rises to 12 and absorbs the
rest: T - (s_X - 1) > 12 - s_X blocks, at least one absorbed).  Then
for z = 2 or 6 (z + 3 < 11): X gives 2 blocks to C (1 -> 3) and one to
each of z - 1 zero columns (X is at 11 - z), C gives one back to X (X at
12 - z from below) and one to the last zero column (C at 1): z + 3
moves.  For z = 10: X gives one block to C (1 -> 2, main zero, from
below) and one to each zero column: 11 moves, X at 1.  The plan is
replayed against the model (qgolog_blocks_optimal_replay) before it is
returned, closeness and length checked.  relay_plan/5 fails outside the
family (other scale shape, a goal not zero, z not 2, 6 or 10, fewer than
two nonzero columns, T =< 11 + z).  The tests compare it with the exact
search on every small case of the family.

    ?- paper_scale(S), length(G, 4), maplist(=(zero), G),
       relay_plan(S, [medium, medium, zero, zero], G, P, K).
    K = k(1, 2, 12).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/paper)).
:- use_module(library(qgolog/blocks/belief_table)).
:- use_module(library(qgolog/blocks/optimal_types), [runs_moves/4]).
:- use_module(library(qgolog/blocks/optimal_replay)).

%!  relay_plan(+Scale, +Observed:list(atom), +Goal:list(atom),
%!             -Plan:list, -Key) is semidet.
%
%   Plan is a shortest plan to a closest situation, Key = k(Failing,
%   Distance, Moves) its end, for the family of the module comment
%   (every goal zero, the last failing column on a tie from below);
%   fails outside it.  The input is trusted (qgolog_blocks_optimal
%   checks it).

relay_plan(Scale, Observed, Goal, Plan, Key) :-
    scale_quality_names(Scale, Names),
    length(Names, 4),
    scale_granularity(Scale, 4),
    Names = [Zero|_],
    \+ ( member(G, Goal), G \== Zero ),
    maplist(start_position(Scale), Names, Starts),
    pairs_keys_values(StartOf, Names, Starts),
    foldl(column_start(StartOf), Observed, Columns, 1, _),
    relay_counts(Columns, s(Z, NZ, T, SMax)),
    memberchk(Z, [2, 6, 10]),
    NZ >= 2,
    T > 11 + Z,
    Top = 12,
    E is Top - Z,
    D is (E - 2) // 4,
    relay_columns(Columns, SMax, X, C, Zeros),
    TX is T - (SMax - 1),
    L is TX + min(Z + 3, 11),
    relay_runs(Columns, X, C, Zeros, Z, TX, Takes, Puts),
    length(Observed, N),
    relay_tables(Scale, Zero, Names, Starts, Columns, Tables),
    foldl(add_run, Takes, 0, L1),
    L1 =:= L,
    runs_replay_closeness(Tables, N, Takes, Puts, 1-D1),
    D1 =:= D,
    runs_moves(Takes, Puts, Plan, []),
    Key = k(1, D, L).

start_position(Scale, Q, S) :-
    observed_belief(Scale, Q, pb(S, _)).

%   Columns: c(Index, Quality, Start) in column order.
column_start(StartOf, Q, c(I, Q, S), I, I1) :-
    memberchk(Q-S, StartOf),
    I1 is I + 1.

%   s(Zeros, Nonzero, T, Largest start), the sums in separate arguments
%   while the columns are walked.
relay_counts(Columns, s(Z, N, T, M)) :-
    relay_counts(Columns, 0, Z, 0, N, 0, T, 0, M).

relay_counts([], Z, Z, N, N, T, T, M, M).
relay_counts([c(_, _, S)|Cs], Z0, Z, N0, N, T0, T, M0, M) :-
    (   S =:= 0
    ->  Z1 is Z0 + 1,
        relay_counts(Cs, Z1, Z, N0, N, T0, T, M0, M)
    ;   N1 is N0 + 1,
        T1 is T0 + S - 1,
        M1 is max(M0, S),
        relay_counts(Cs, Z0, Z, N1, N, T1, T, M1, M)
    ).

%   X: the first column of start SMax; C: the first other nonzero
%   column; Zeros: the zero columns in order.
relay_columns(Columns, SMax, X, C, Zeros) :-
    once(member(c(X, _, SMax), Columns)),
    once(( member(c(C, _, SC), Columns), C =\= X, SC > 0 )),
    findall(I, member(c(I, _, 0), Columns), Zeros).

%   The plan as take runs and put runs (zipped by runs_moves/4): every
%   nonzero column but X gives its s - 1 blocks to X; then the relay
%   (z = 2, 6) or X's way down (z = 10).
relay_runs(Columns, X, C, Zeros, Z, TX, Takes, Puts) :-
    foldl(descent_run(X), Columns, Takes, Takes1),
    Puts = [X-TX|Puts1],
    (   Z =:= 10
    ->  Takes1 = [X-11],
        Puts1 = [C-1|ZeroRuns],
        maplist(one_put, Zeros, ZeroRuns)
    ;   Z1 is Z + 1,
        Takes1 = [X-Z1, C-2],
        front_last(Zeros, First, Last),
        maplist(one_put, First, FirstRuns),
        append([C-2|FirstRuns], [X-1, Last-1], Puts1)
    ).

%   The elements but the last, and the last.
front_last([X|Xs], Front, Last) :-
    front_last_(Xs, X, Front, Last).

front_last_([], X, [], X).
front_last_([Y|Ys], X, [X|Front], Last) :-
    front_last_(Ys, Y, Front, Last).

descent_run(X, c(I, _, S), Runs0, Runs) :-
    (   ( I =:= X ; S =:= 0 )
    ->  Runs0 = Runs
    ;   K is S - 1,
        Runs0 = [I-K|Runs]
    ).

one_put(I, I-1).

add_run(_-K, L0, L) :-
    L is L0 + K.

%   One replay table per quality seen: its columns, its start belief,
%   the belief table for goal zero.
relay_tables(Scale, Zero, Names, Starts, Columns, Tables) :-
    foldl(quality_table(Scale, Zero, Columns), Names, Starts, Tables0, []),
    Tables = Tables0.

quality_table(Scale, Zero, Columns, Q, _, T0, T) :-
    findall(I, member(c(I, Q, _), Columns), Is),
    (   Is == []
    ->  T0 = T
    ;   observed_belief(Scale, Q, B0),
        belief_table(Scale, [Zero], [B0], table(Trans, Close)),
        T0 = [tt(Trans, Close, Zero, B0, Is)|T]
    ).
