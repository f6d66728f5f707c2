:- module(qgolog_blocks_world,
          [ observe_counts/3,           % +Scale, +Counts, -Qualities
            execute_plan/4,             % +Counts0, +Plan, -Counts, -Failed
            execute_move/4,             % +Move, +Counts0, -Counts, -Ok
            column_achieved/3,          % +Scale, +Count, +Goal
            columns_achieved/4          % +Scale, +Counts, +Goal, -Booleans
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The simulated world of the moving-blocks problem

The world holds the true counts of the columns, which the robot never sees
after the first observation.  A plan runs open loop: a move from a truly
empty column fails (nothing is moved, the robot does not notice) and the
plan goes on.  A column has reached its goal when its true final count
lies in the goal quality's interval.

Counts are lists of non-negative integers, column 1 first; moves are
`move(From, To)` with columns numbered from 1.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).

%!  observe_counts(+Scale, +Counts:list(nonneg), -Qualities:list(atom)) is det.
%
%   The qualities the robot assigns to columns with these true counts.

observe_counts(Scale, Counts, Qualities) :-
    must_be(list(nonneg), Counts),
    maplist(count_quality(Scale), Counts, Qualities).

%!  execute_plan(+Counts0, +Plan, -Counts, -Failed:nonneg) is det.
%
%   Run Plan on the true counts Counts0; Failed is the number of moves
%   that found their source column empty.

execute_plan(Counts0, Plan, Counts, Failed) :-
    must_be(list(nonneg), Counts0),
    must_be(list, Plan),
    length(Counts0, N),
    (   N =:= 0
    ->  Is = []
    ;   numlist(1, N, Is)
    ),
    pairs_keys_values(Pairs, Is, Counts0),
    list_to_assoc(Pairs, A0),
    foldl(execute_counting(N), Plan, A0-0, A-Failed),
    assoc_to_values(A, Counts).

%   The counts are kept in an assoc by column, so that a plan of M moves
%   on N columns runs in O(M log N) (execute_move/4 works on the list).
execute_counting(N, Move, A0-F0, A-F) :-
    checked_move(N, Move, From, To),
    get_assoc(From, A0, Source),
    (   Source =:= 0
    ->  A = A0,
        F is F0 + 1
    ;   S1 is Source - 1,
        put_assoc(From, A0, S1, A1),
        get_assoc(To, A1, Target),
        T1 is Target + 1,
        put_assoc(To, A1, T1, A),
        F = F0
    ).

checked_move(N, Move, From, To) :-
    (   Move = move(From, To),
        integer(From), integer(To),
        From \== To,
        between(1, N, From),
        between(1, N, To)
    ->  true
    ;   domain_error(move, Move)
    ).

%!  execute_move(+Move, +Counts0, -Counts, -Ok:boolean) is det.
%
%   One move in the world.  Ok is `false` when the source column is
%   empty; then nothing changes.
%
%   @error domain_error(move, Move) for a move that names no two
%   distinct columns.

execute_move(Move, Counts0, Counts, Ok) :-
    length(Counts0, N),
    checked_move(N, Move, From, To),
    nth1(From, Counts0, Source),
    (   Source =:= 0
    ->  Counts = Counts0,
        Ok = false
    ;   S1 is Source - 1,
        replace_nth1(From, Counts0, S1, Counts1),
        nth1(To, Counts1, Target),
        T1 is Target + 1,
        replace_nth1(To, Counts1, T1, Counts),
        Ok = true
    ).

replace_nth1(I, List0, X, List) :-
    nth1(I, List0, _, Rest),
    nth1(I, List, X, Rest).

%!  column_achieved(+Scale, +Count, +Goal) is semidet.
%
%   Count lies in the interval of the goal quality.

column_achieved(Scale, Count, Goal) :-
    scale_quality_interval(Scale, Goal, Low, High),
    Count >= Low,
    Count =< High.

%!  columns_achieved(+Scale, +Counts, +Goal, -Booleans) is det.

columns_achieved(Scale, Counts, Goal, Booleans) :-
    maplist(achieved_boolean(Scale), Counts, Goal, Booleans).

achieved_boolean(Scale, Count, Goal, Boolean) :-
    (   column_achieved(Scale, Count, Goal)
    ->  Boolean = true
    ;   Boolean = false
    ).
