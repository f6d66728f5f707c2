/*  The paper's moving-blocks domain (domains/moving_blocks.pl) written
    with graded declarations (docs/GRADED.md): the degree fluents, the
    main belief and their causal laws are generated from the scale.

    Run it:   bin/qgolog run domains/moving_blocks_graded.pl
*/

col(N) :- N=1; N=2; N=3; N=4; N=5.

prim_action(move(X,Y)) :- col(X), col(Y).

/* The hidden height of each column, seen through the paper's scale. */
graded(height(C), scale(paper)) :- col(C).

graded_effect(move(X,_), height(X), -1).
graded_effect(move(_,Y), height(Y), +1).

/* Fig. 9: take only from another column not believed empty. */
poss(move(X,Y), and(neg(X=Y), neg(believed(height(X), zero)))).

/* Table 3: what the robot sees, and the goal. */
graded_initially(height(1), medium).
graded_initially(height(2), small).
graded_initially(height(3), zero).
graded_initially(height(4), large).
graded_initially(height(5), medium).

graded_goal(height(1), small).
graded_goal(height(2), small).
graded_goal(height(3), medium).
graded_goal(height(4), medium).
graded_goal(height(5), small).

proc(main, shortest([star(pi(X, pi(Y, move(X,Y)))), ?(graded_goals)],
                    N^graded_steps_needed(N))).
