:- module(qgolog_qbelief_laws,
          [ paper_laws/3,               % +Scale, +Columns, -Clauses
            paper_initially/5           % +Scale, +Columns, +Observed, +Goal, -Clauses
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The paper's moving-blocks action theory, generated for any scale

The paper writes the causal laws of `move(X,Y)` by hand for four qualities
(its Fig. 7).  The same laws follow from the triangular model for any scale
fit for the paper model (qgolog_qbelief_scale:scale_granularity/2): with step
`1/G`, taking a block from X moves degree from the highest quality of X that
has any to the quality below it, and putting one on Y moves degree from the
lowest quality of Y that has any to the quality above it, except that
nothing happens once the top quality has degree 1.  The main belief
switches to the quality that gains degree when its new degree is above
1/2, exactly as in the paper's law for `believe`.

The clauses are in the form accepted by qgolog_golog_domain:domain_from_clauses/3:

    col(1). ... col(N).
    prim_action(move(X,Y)) :- col(X), col(Y).
    prim_fluent(Q(N)) :- col(N).          % one per quality
    prim_fluent(goal(N)) :- col(N).
    prim_fluent(believe(N)) :- col(N).
    causal_val(move(X,_), Q(X), V, Cond). ...
    poss(move(X,Y), and(neg(X=Y), neg(believe(X)=Zero))).
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).

%!  paper_laws(+Scale, +Columns:list(integer), -Clauses:list) is det.
%
%   The whole moving-blocks domain for Scale and the given column names,
%   without initial values (see paper_initially/5).
%
%   @error qgolog(not_paper_scale(_,_)) if Scale does not fit the model.

paper_laws(Scale, Columns, Clauses) :-
    must_be(list(integer), Columns),
    scale_granularity(Scale, G),
    scale_quality_names(Scale, Names),
    Step is 1 rdiv G,
    findall(col(C), member(C, Columns), Cols),
    findall((prim_fluent(F) :- col(N)),
            ( member(Q, Names), F =.. [Q, N] ), QFluents),
    findall(Law, take_law(Names, Step, Law), TakeLaws),
    findall(Law, put_law(Names, Step, Law), PutLaws),
    Names = [Zero|_],
    append([ Cols,
             [ (prim_action(move(X,Y)) :- col(X), col(Y)) ],
             QFluents,
             [ (prim_fluent(goal(N1)) :- col(N1)),
               (prim_fluent(believe(N2)) :- col(N2)) ],
             TakeLaws,
             PutLaws,
             [ poss(move(X1,Y1), and(neg(X1=Y1), neg(believe(X1)=Zero))) ]
           ], Clauses).

%   Taking from X when Hi is the highest quality with a positive degree:
%   Hi loses a step, the quality below (Lo) gains one.
take_law(Names, Step, causal_val(move(X,_), Fluent, V, Cond)) :-
    nextto(Lo, Hi, Names),
    above(Names, Hi, Above),
    HiX =.. [Hi, X],
    LoX =.. [Lo, X],
    (   Above = none
    ->  Guard = (HiX > 0)
    ;   AboveX =.. [Above, X],
        Guard = and(HiX > 0, neg(AboveX > 0))
    ),
    law(Guard, HiX, LoX, Step, X, Lo, Fluent, V, Cond).

%   Putting on Y when Lo is the lowest quality with a positive degree and
%   not the top: Lo loses a step, the quality above (Hi) gains one.
put_law(Names, Step, causal_val(move(_,Y), Fluent, V, Cond)) :-
    nextto(Lo, Hi, Names),
    below(Names, Lo, Below),
    LoY =.. [Lo, Y],
    HiY =.. [Hi, Y],
    (   Below = none
    ->  Guard = (LoY > 0)
    ;   BelowY =.. [Below, Y],
        Guard = and(LoY > 0, neg(BelowY > 0))
    ),
    law(Guard, LoY, HiY, Step, Y, Hi, Fluent, V, Cond).

%   The three laws of one case: the losing degree, the gaining degree and
%   the main belief.
law(Guard, Loses, _, Step, _, _, Loses, V, and(Guard, V is Loses - Step)).
law(Guard, _, Gains, Step, _, _, Gains, V, and(Guard, V is Gains + Step)).
law(Guard, _, Gains, Step, Col, Quality, believe(Col), Quality,
    and(Guard, Gains + Step > 1r2)).

above(Names, Q, Above) :-
    (   nextto(Q, A, Names)
    ->  Above = A
    ;   Above = none
    ).

below(Names, Q, Below) :-
    (   nextto(B, Q, Names)
    ->  Below = B
    ;   Below = none
    ).

%!  paper_initially(+Scale, +Columns, +Observed, +Goal, -Clauses) is det.
%
%   The `initially/2` facts of columns seen as Observed with goal
%   qualities Goal (lists of qualities, one per column): degree 1 for
%   the seen quality, main belief that quality, `goal(C)` the goal.

paper_initially(Scale, Columns, Observed, Goal, Clauses) :-
    must_be(list, Observed),
    must_be(list, Goal),
    scale_quality_names(Scale, Names),
    findall(initially(F, D),
            ( nth1(I, Columns, C),
              nth1(I, Observed, Seen),
              member(Q, Names),
              F =.. [Q, C],
              (   Q == Seen -> D = 1 ; D = 0 )
            ),
            Degrees),
    findall(initially(believe(C), Seen),
            ( nth1(I, Columns, C), nth1(I, Observed, Seen) ),
            Believes),
    findall(initially(goal(C), G),
            ( nth1(I, Columns, C), nth1(I, Goal, G) ),
            Goals),
    append([Degrees, Believes, Goals], Clauses).
