:- module(qgolog_qbelief_graded_beliefs,
          [ graded_quantities/2,        % +Domain, -Quantities
            graded_belief/3             % +State, +Quantity, -Belief
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The beliefs of a graded domain, read from its generated fluents

A domain with graded declarations (qgolog_qbelief_graded) has, for every
instance H of a graded quantity, the fact
`qgolog_graded_quantity(H, Model, Names)` and the fluents of its model.
graded_quantities/2 lists the instances; graded_belief/3 reads one of
them in a state as a dict

    belief{quantity:H, model:M, degrees:[Q-D, ...], above:A,
           main:Q, figures:F}

Degrees are every quality of the scale in order (exact rationals); A is
`none` for the paper model, else the share above the top of the scale;
F is the model's own figures: `position(P)` (paper: the belief
position, in steps of 1/G), `counts(Low, High)` (interval: the counts
still possible), `distribution(Dist)` (probability: `Count-P` pairs).
An unknown fluent (forgotten by a law) reads as the atom `unknown`.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval), [bounded_call/2]).

%!  graded_quantities(+Domain, -Quantities:list) is det.
%
%   `quantity(H, Model, Names)` for every ground instance H of the
%   graded quantities of Domain, in declaration order; [] for a domain
%   without graded declarations.  Model is `paper`, `interval` or
%   `probability(Confidence)`.

graded_quantities(Domain, Qs) :-
    must_be(atom, Domain),
    (   current_predicate(Domain:qgolog_graded_quantity/3)
    ->  findall(quantity(H, M, Ns),
                ( bounded_call(Domain, qgolog_graded_quantity(H, M, Ns)),
                  ground(H)
                ),
                Qs0),
        list_to_set(Qs0, Qs)
    ;   Qs = []
    ).

%!  graded_belief(+State, +Quantity, -Belief:dict) is det.
%
%   The belief about Quantity (a term of graded_quantities/2) in State.

graded_belief(State, quantity(H, Model, Names), Belief) :-
    maplist(degree_pair(State, H), Names, Degrees),
    value(State, belief(H), Main),
    model_figures(Model, State, H, Above, Figures),
    model_name(Model, Name),
    Belief = belief{quantity:H, model:Name, degrees:Degrees, above:Above,
                    main:Main, figures:Figures}.

model_name(probability(_), probability) :- !.
model_name(M, M).

degree_pair(State, H, Q, Q-D) :-
    value(State, degree(H, Q), D).

model_figures(paper, State, H, none, position(P)) :-
    value(State, belief_position(H), P).
model_figures(interval, State, H, A, counts(L, U)) :-
    value(State, degree_above(H), A),
    value(State, belief_low(H), L),
    value(State, belief_high(H), U).
model_figures(probability(_), State, H, A, distribution(D)) :-
    value(State, degree_above(H), A),
    value(State, belief_distribution(H), D).

value(State, F, V) :-
    (   state_value(State, F, V0)
    ->  V = V0
    ;   V = unknown
    ).
