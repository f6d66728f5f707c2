/*  The moving-blocks domain of the paper, in the paper's own syntax.

    P. A. Wałęga, "Reasoning for Moving Blocks Problem: Formal
    Representation and Implementation", Section 3 (Figures 5-9).

    Five columns; four qualities Large, Medium, Small and Zero with
    granularity 4, so every block moved changes a degree by 0.25.  The
    paper shows only the first three causal laws (Fig. 7, taking a block
    from a column believed large); the others follow the same pattern and
    are spelled out here, for taking (from X) and for putting (onto Y).
    The initial situation is the paper's Table 3 (columns seen as Medium,
    Small, Zero, Large, Medium; goal Small, Small, Medium, Medium, Small);
    QGolog's planners replace it by the scenario they are given.

    Run it:   bin/qgolog run domains/moving_blocks.pl
*/

/* Constants (Fig. 5) */

col(N) :- N=1; N=2; N=3; N=4; N=5.

/* Actions (Fig. 6) */

prim_action(move(X,Y)) :- col(X), col(Y).

/* Fluents (Fig. 7) */

prim_fluent(large(N))   :- col(N).
prim_fluent(medium(N))  :- col(N).
prim_fluent(small(N))   :- col(N).
prim_fluent(zero(N))    :- col(N).
prim_fluent(goal(N))    :- col(N).
prim_fluent(believe(N)) :- col(N).

/* Causal laws (Fig. 8 and the rest of the pattern) */

/* Taking the top block of X, when X was believed large so far (Fig. 8):
   large(X) decreases, medium(X) increases, and the main belief becomes
   medium once medium(X) is above 0.5. */
causal_val(move(X,_),large(X),N,and(N is large(X)-0.25,large(X)>0.0)).
causal_val(move(X,_),medium(X),N,and(N is medium(X)+0.25,large(X)>0.0)).
causal_val(move(X,_),believe(X),medium,and((medium(X)+0.25)>0.5,large(X)>0.0)).

/* Taking from X believed medium at most (large(X) is 0). */
causal_val(move(X,_),medium(X),N,and(N is medium(X)-0.25,and(medium(X)>0.0,neg(large(X)>0.0)))).
causal_val(move(X,_),small(X),N,and(N is small(X)+0.25,and(medium(X)>0.0,neg(large(X)>0.0)))).
causal_val(move(X,_),believe(X),small,and((small(X)+0.25)>0.5,and(medium(X)>0.0,neg(large(X)>0.0)))).

/* Taking from X believed small at most (medium(X) and large(X) are 0). */
causal_val(move(X,_),small(X),N,and(N is small(X)-0.25,and(small(X)>0.0,neg(medium(X)>0.0)))).
causal_val(move(X,_),zero(X),N,and(N is zero(X)+0.25,and(small(X)>0.0,neg(medium(X)>0.0)))).
causal_val(move(X,_),believe(X),zero,and((zero(X)+0.25)>0.5,and(small(X)>0.0,neg(medium(X)>0.0)))).

/* Putting a block on Y, when zero(Y) is still positive. */
causal_val(move(_,Y),zero(Y),N,and(N is zero(Y)-0.25,zero(Y)>0.0)).
causal_val(move(_,Y),small(Y),N,and(N is small(Y)+0.25,zero(Y)>0.0)).
causal_val(move(_,Y),believe(Y),small,and((small(Y)+0.25)>0.5,zero(Y)>0.0)).

/* Putting on Y believed small at least (zero(Y) is 0). */
causal_val(move(_,Y),small(Y),N,and(N is small(Y)-0.25,and(small(Y)>0.0,neg(zero(Y)>0.0)))).
causal_val(move(_,Y),medium(Y),N,and(N is medium(Y)+0.25,and(small(Y)>0.0,neg(zero(Y)>0.0)))).
causal_val(move(_,Y),believe(Y),medium,and((medium(Y)+0.25)>0.5,and(small(Y)>0.0,neg(zero(Y)>0.0)))).

/* Putting on Y believed medium at least (zero(Y) and small(Y) are 0).
   Once large(Y) is 1 no law fires: belief saturates at the top. */
causal_val(move(_,Y),medium(Y),N,and(N is medium(Y)-0.25,and(medium(Y)>0.0,neg(small(Y)>0.0)))).
causal_val(move(_,Y),large(Y),N,and(N is large(Y)+0.25,and(medium(Y)>0.0,neg(small(Y)>0.0)))).
causal_val(move(_,Y),believe(Y),large,and((large(Y)+0.25)>0.5,and(medium(Y)>0.0,neg(small(Y)>0.0)))).

/* Preconditions (Fig. 9): a block can be taken from X unless the robot
   believes X is empty (and X is another column than Y). */

poss(move(X,Y), and(neg(X=Y), neg(believe(X)=zero))).

/* The initial situation: the paper's Table 3 as the robot sees it. */

initially(large(N), 0.0)  :- col(N), \+ N = 4.
initially(large(4), 1.0).
initially(medium(N), 1.0) :- N = 1 ; N = 5.
initially(medium(N), 0.0) :- col(N), \+ N = 1, \+ N = 5.
initially(small(2), 1.0).
initially(small(N), 0.0)  :- col(N), \+ N = 2.
initially(zero(3), 1.0).
initially(zero(N), 0.0)   :- col(N), \+ N = 3.
initially(believe(1), medium).
initially(believe(2), small).
initially(believe(3), zero).
initially(believe(4), large).
initially(believe(5), medium).
initially(goal(1), small).
initially(goal(2), small).
initially(goal(3), medium).
initially(goal(4), medium).
initially(goal(5), small).

/* The robot's task: a shortest sequence of moves after which, for every
   column, the degree of belief in its goal quality is above 0.5. */

proc(goal_met(N),
     ?(or(and(goal(N)=large, large(N)>0.5),
       or(and(goal(N)=medium, medium(N)>0.5),
       or(and(goal(N)=small, small(N)>0.5),
          and(goal(N)=zero, zero(N)>0.5)))))).

/* A lower bound on the moves still needed, for QGolog's shortest-first
   search (not in the paper).  A column's belief is a position
   p = 4*(small + 2*medium + 3*large) from 0 (zero) to 12 (large); its
   goal quality k (zero 0 ... large 3) has degree above 0.5 exactly when
   p is within 1 of 4k.  Every move takes one step down from one column
   and gives at most one step up to another, so at least as many moves
   are needed as the columns together must go down, and as they must go
   up. */

quality_index(zero, 0).
quality_index(small, 1).
quality_index(medium, 2).
quality_index(large, 3).

column_need(c(S, M, L, G), Down, Up) :-
    quality_index(G, K),
    P is round(4 * (S + 2*M + 3*L)),
    Low is max(0, 4*K - 1),
    High is min(12, 4*K + 1),
    Down is max(0, P - High),
    Up is max(0, Low - P).

moves_needed(Columns, N) :-
    columns_need(Columns, 0, Down, 0, Up),
    N is max(Down, Up).

columns_need([], Down, Down, Up, Up).
columns_need([C|Cs], Down0, Down, Up0, Up) :-
    column_need(C, D, U),
    Down1 is Down0 + D,
    Up1 is Up0 + U,
    columns_need(Cs, Down1, Down, Up1, Up).

/* The robot's task: a shortest sequence of moves after which every
   column's goal test holds: shortest/2 searches breadth-first in effect
   (iterative deepening on moves + the bound above), so it returns the
   shortest plan that comes first in the order of the actions. */

proc(main,
     shortest([star(pi(X, pi(Y, move(X,Y)))),
               goal_met(1), goal_met(2), goal_met(3), goal_met(4), goal_met(5)],
              N^moves_needed([c(small(1), medium(1), large(1), goal(1)),
                              c(small(2), medium(2), large(2), goal(2)),
                              c(small(3), medium(3), large(3), goal(3)),
                              c(small(4), medium(4), large(4), goal(4)),
                              c(small(5), medium(5), large(5), goal(5))], N))).

/* The same task without the bound (plain breadth-first search). */

proc(main_bfs,
     shortest([star(pi(X, pi(Y, move(X,Y)))),
               goal_met(1), goal_met(2), goal_met(3), goal_met(4), goal_met(5)])).

/*  Example:

    $ bin/qgolog run domains/moving_blocks.pl
    move(1,2)
    move(1,3)
    move(1,3)
    move(4,3)
    move(4,3)
    move(4,3)
    move(5,3)
    move(5,3)
    move(5,3)
*/
