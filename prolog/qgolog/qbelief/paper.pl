:- module(qgolog_qbelief_paper,
          [ observed_belief/3,          % +Scale, +Quality, -Belief
            belief_degrees/3,           % +Scale, +Belief, -Pairs
            belief_degree/4,            % +Scale, +Belief, +Quality, -Degree
            belief_main/2,              % +Belief, -Quality
            belief_after_take/3,        % +Scale, +Belief0, -Belief
            belief_after_put/3,         % +Scale, +Belief0, -Belief
            take_possible/2,            % +Scale, +Belief
            goal_holds/3,               % +Scale, +Belief, +Goal
            goal_positions/4,           % +Scale, +Goal, -Low, -High
            position_degrees/3          % +Scale, +Position, -Pairs
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper's triangular belief model, made exact

A column the robot saw as quality `q_j` is believed to sit at the prototype
position `P = G*j` (G the granularity of the scale, 4 in the paper).  Taking a
block moves the position down by one, putting one moves it up by one, except
at the top prototype, where belief saturates and a put changes nothing.
Degrees are triangular,

    d_k = max(0, 1 - |P - G*k| / G)

so they always sum to 1 and change by 1/G per block: the paper's Tables 1
and 2.  The main belief (the fluent `believe`) is the quality of largest
degree; on a tie it keeps its previous value.

A belief is the term `pb(P, Main)`.  Degrees are exact rationals.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/qbelief/scale)).

%!  observed_belief(+Scale, +Quality, -Belief) is det.
%
%   The belief of a column seen as Quality: degree 1 for Quality.

observed_belief(Scale, Quality, pb(P, Quality)) :-
    scale_granularity(Scale, G),
    (   scale_quality_index(Scale, Quality, J)
    ->  P is G*J
    ;   scale_quality_names(Scale, Names),
        throw(error(qgolog(unknown_quality(Quality, Names)), _))
    ).

%!  belief_main(+Belief, -Quality) is det.

belief_main(pb(_, Q), Q).

%!  position_degrees(+Scale, +Position:integer, -Pairs) is det.
%
%   Pairs is `Quality-Degree` for every quality of Scale, in scale order.

position_degrees(Scale, P, Pairs) :-
    scale_granularity(Scale, G),
    scale_quality_names(Scale, Names),
    foldl(position_degree(G, P), Names, Pairs, 0, _).

position_degree(G, P, Q, Q-D, K, K1) :-
    D is max(0, G - abs(P - G*K)) rdiv G,
    K1 is K + 1.

%!  belief_degrees(+Scale, +Belief, -Pairs) is det.
%
%   The degree of every quality of Scale, as `Quality-Degree`.

belief_degrees(Scale, pb(P, _), Pairs) :-
    position_degrees(Scale, P, Pairs).

%!  belief_degree(+Scale, +Belief, +Quality, -Degree) is det.

belief_degree(Scale, pb(P, _), Quality, D) :-
    scale_granularity(Scale, G),
    scale_quality_index(Scale, Quality, K),
    D is max(0, G - abs(P - G*K)) rdiv G.

%!  take_possible(+Scale, +Belief) is semidet.
%
%   The paper's precondition of `move(X,_)`: the main belief about X is
%   not the zero quality (the first of the scale).

take_possible(Scale, pb(_, Main)) :-
    Scale.qualities = [q(Zero,_,_)|_],
    Main \== Zero.

%!  belief_after_take(+Scale, +Belief0, -Belief) is det.
%
%   The belief after a block is taken from the column.
%
%   @error domain_error(take_possible, Belief0) if the precondition fails.

belief_after_take(Scale, B0, B) :-
    (   take_possible(Scale, B0)
    ->  B0 = pb(P0, Main0),
        P is P0 - 1,
        main_after(Scale, P, Main0, Main),
        B = pb(P, Main)
    ;   domain_error(take_possible, B0)
    ).

%!  belief_after_put(+Scale, +Belief0, -Belief) is det.
%
%   The belief after a block is put on the column; at the top prototype
%   belief saturates and nothing changes.

belief_after_put(Scale, B0, B) :-
    B0 = pb(P0, Main0),
    scale_granularity(Scale, G),
    scale_top_index(Scale, Top),
    (   P0 >= G*Top
    ->  B = B0
    ;   P is P0 + 1,
        main_after(Scale, P, Main0, Main),
        B = pb(P, Main)
    ).

%   The quality of largest degree; on a tie the previous main belief.
main_after(Scale, P, Main0, Main) :-
    position_degrees(Scale, P, Pairs),
    pairs_values(Pairs, Degrees),
    max_list(Degrees, Max),
    (   include(degree_is(Max), Pairs, [Q-_])
    ->  Main = Q
    ;   Main = Main0
    ).

degree_is(Max, _-D) :-
    D =:= Max.

%!  goal_holds(+Scale, +Belief, +Goal) is semidet.
%
%   The paper's strict goal test: the degree of Goal is greater than 1/2.

goal_holds(Scale, B, Goal) :-
    belief_degree(Scale, B, Goal, D),
    D > 1r2.

%!  goal_positions(+Scale, +Goal, -Low, -High) is det.
%
%   The positions whose degree of Goal is greater than 1/2: Low..High.

goal_positions(Scale, Goal, Low, High) :-
    scale_granularity(Scale, G),
    scale_top_index(Scale, Top),
    scale_quality_index(Scale, Goal, J),
    Low is max(0, G*J - (G-1)//2),
    High is min(G*Top, G*J + (G-1)//2).
