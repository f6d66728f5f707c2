:- module(qgolog_golog_state,
          [ initial_state/2,            % +Domain, -State
            state_value/3,              % +State, +Fluent, -Value
            state_pairs/2,              % +State, -Pairs
            state_update/3,             % +State0, +Pairs, -State
            state_domain/2,             % +State, -Domain
            state_values/2,             % +State, -Values
            values_state/3,             % +Domain, +Values, -State
            fluent_value_in/4           % +Domain, +Fluent, +Values, -Value
          ]).

/** <module> States of a domain: a map fluent -> value

A state is the term `state(Domain, Values)` where Values is a flat term
`v(V1, ..., Vn)` holding the value of the I-th ground fluent of Domain in
standard order of fluents (the index is fixed when the domain is loaded).
States are ground and canonical: two states with the same values are `==`
and can serve as keys of a visited set.

The engine progresses states explicitly (qgolog_golog_progress:state_after/4);
nothing here is asserted or retracted.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- multifile prolog:message//1.

%!  initial_state(+Domain:atom, -State) is det.
%
%   State is the initial state of Domain (its `initially/2` values).
%
%   @error domain_error(qgolog_golog_domain, Domain) if Domain is not loaded.

initial_state(Domain, State) :-
    must_be_domain(Domain),
    Domain:'$golog_initial'(Values),
    State = state(Domain, Values).

%!  state_value(+State, +Fluent, -Value) is semidet.
%
%   Value is the value of Fluent in State.  A non-ground Fluent enumerates
%   the ground fluents it unifies with, in standard order.
%
%   @error qgolog(unknown_fluent(Fluent)) if a ground Fluent is not a
%   fluent of the state's domain.

state_value(state(Domain, Values), Fluent, Value) :-
    fluent_value_in(Domain, Fluent, Values, Value).

%!  fluent_value_in(+Domain, +Fluent, +Values, -Value) is nondet.
%
%   Value of Fluent in the value vector Values of Domain (the worker of
%   state_value/3, used by compiled conditions).

fluent_value_in(Domain, Fluent, Values, Value) :-
    (   ground(Fluent)
    ->  (   Domain:'$golog_fluent'(Fluent, I)
        ->  arg(I, Values, Value)
        ;   throw(error(qgolog(unknown_fluent(Fluent)), _))
        )
    ;   Domain:'$golog_fluent'(Fluent, I),
        arg(I, Values, Value)
    ).

%!  state_pairs(+State, -Pairs:list(pair)) is det.
%
%   Pairs is `Fluent-Value` for every fluent, in standard order of fluents.

state_pairs(state(Domain, Values), Pairs) :-
    Domain:'$golog_fluents'(Fluents),
    Values =.. [_|Vs],
    pairs_keys_values(Pairs, Fluents, Vs).

%!  state_update(+State0, +Pairs:list(pair), -State) is det.
%
%   State is State0 with each `Fluent-Value` of Pairs set (e.g. a sensing
%   result).  Values must be ground.
%
%   @error qgolog(unknown_fluent(F)) for a fluent not of the domain.

state_update(state(Domain, Values0), Pairs, State) :-
    must_be(list, Pairs),
    Values0 =.. [F|Vs0],
    foldl(update_pair(Domain), Pairs, Vs0, Vs),
    Values =.. [F|Vs],
    State = state(Domain, Values).

update_pair(Domain, Fluent-Value, Vs0, Vs) :-
    must_be(ground, Fluent),
    must_be(ground, Value),
    (   Domain:'$golog_fluent'(Fluent, I)
    ->  I0 is I - 1,
        length(Prefix, I0),
        append(Prefix, [_|Rest], Vs0),
        append(Prefix, [Value|Rest], Vs)
    ;   throw(error(qgolog(unknown_fluent(Fluent)), _))
    ).

%!  state_domain(+State, -Domain) is det.
%!  state_values(+State, -Values) is det.
%!  values_state(+Domain, +Values, -State) is det.
%
%   Access to the parts of a state, for the other engine modules.

state_domain(state(Domain, _), Domain).

state_values(state(_, Values), Values).

values_state(Domain, Values, state(Domain, Values)).

must_be_domain(Domain) :-
    must_be(atom, Domain),
    (   current_predicate(Domain:'$golog_initial'/1)
    ->  true
    ;   domain_error(qgolog_golog_domain, Domain)
    ).

prolog:message(error(qgolog(unknown_fluent(F)), _)) -->
    [ '~q is not a fluent of the domain.'-[F] ].
