:- module(qgolog_golog_progress,
          [ action_possible/3,          % +Domain, ?Action, +State
            state_after/4,              % +Domain, +Action, +State0, -State
            action_id/3,                % +Domain, ?Action, -Id
            values_possible/3,          % +Domain, +Id, +Values
            values_after/5              % +Domain, +Action, +Id, +Values0, -Values
          ]).

/** <module> Progression of states by actions

`state_after/4` applies a primitive action: every causal law of the
action is evaluated in the state *before* the action and all effects are
applied together; fluents no law touches keep their value (the frame
rule).  Two laws giving one fluent different values is an error naming
both.  Preconditions are checked separately by action_possible/3.

The laws and preconditions were compiled per ground action when the
domain was loaded (qgolog_golog_domain), so this module only runs the compiled
clauses `$golog_poss/2` and `$golog_effects/3` of the domain module.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/golog/state)).

:- multifile prolog:message//1.

%!  action_possible(+Domain, ?Action, +State) is nondet.
%
%   Action is a ground action of Domain whose precondition holds in
%   State.  A partial Action enumerates the matching actions in
%   declaration order.
%
%   @error qgolog(undeclared_action(A)) if a ground Action is not an action.

action_possible(Domain, Action, State) :-
    state_values(State, Values),
    action_id(Domain, Action, Id),
    values_possible(Domain, Id, Values).

%!  action_id(+Domain, ?Action, -Id) is nondet.
%
%   Id is the number of the ground action Action.

action_id(Domain, Action, Id) :-
    (   ground(Action)
    ->  (   Domain:'$golog_action'(Action, Id0)
        ->  Id = Id0
        ;   throw(error(qgolog(undeclared_action(Action)), _))
        )
    ;   Domain:'$golog_action'(Action, Id)
    ).

%!  values_possible(+Domain, +Id, +Values) is semidet.
%
%   The precondition of action number Id holds for value vector Values.

values_possible(Domain, Id, Values) :-
    Domain:'$golog_poss'(Id, Values),
    !.

%!  state_after(+Domain, +Action, +State0, -State) is det.
%
%   State results from doing the ground Action in State0 (no poss check).
%
%   @error qgolog(conflicting_effects(A, F, V1, Src1, V2, Src2)) if two
%   laws give fluent F two different values.

state_after(Domain, Action, State0, State) :-
    must_be(ground, Action),
    state_values(State0, Values0),
    action_id(Domain, Action, Id),
    values_after(Domain, Action, Id, Values0, Values),
    values_state(Domain, Values, State).

%!  values_after(+Domain, +Action, +Id, +Values0, -Values) is det.
%
%   Worker of state_after/4 on value vectors.

values_after(Domain, Action, Id, Values0, Values) :-
    Domain:'$golog_effects'(Id, Values0, Effects0),
    (   Effects0 == []
    ->  Values = Values0
    ;   merge_effects(Effects0, Domain, Action, Effects),
        duplicate_term(Values0, Values),
        set_effects(Effects, Values)
    ).

merge_effects([], _, _, []).
merge_effects([I-(V-Src)|Es0], M, A, [I-V|Es]) :-
    (   ground(V)
    ->  true
    ;   M:'$golog_fluents'(Fs),
        nth1(I, Fs, F),
        throw(error(qgolog(nonground_effect(A, F, V, Src)), _))
    ),
    same_fluent(Es0, I, V, Src, M, A, Es1),
    merge_effects(Es1, M, A, Es).

same_fluent([I-(V2-Src2)|Es0], I, V, Src, M, A, Es) :-
    !,
    (   same_value(V, V2)
    ->  same_fluent(Es0, I, V, Src, M, A, Es)
    ;   M:'$golog_fluents'(Fs),
        nth1(I, Fs, F),
        throw(error(qgolog(conflicting_effects(A, F, V, Src, V2, Src2)), _))
    ).
same_fluent(Es, _, _, _, _, _, Es).

same_value(V1, V2) :-
    (   V1 == V2
    ->  true
    ;   number(V1),
        number(V2),
        V1 =:= V2
    ).

set_effects([], _).
set_effects([I-V|Es], Values) :-
    setarg(I, Values, V),
    set_effects(Es, Values).

prolog:message(error(qgolog(conflicting_effects(A, F, V1, Src1, V2, Src2)), _)) -->
    [ 'Action ~q gives fluent ~q two values: ~q by the law at ~w and ~q by the law at ~w.'-
      [A, F, V1, Where1, V2, Where2] ],
    { src_text(Src1, Where1), src_text(Src2, Where2) }.
prolog:message(error(qgolog(nonground_effect(A, F, V, Src)), _)) -->
    [ 'The law at ~w gives fluent ~q the unbound value ~p for action ~q.'-[Where, F, V, A] ],
    { src_text(Src, Where) }.
prolog:message(error(qgolog(undeclared_action(A)), _)) -->
    [ '~p is not a declared primitive action.'-[A] ].

src_text(src(clauses(Name), I), Text) :- !,
    format(atom(Text), 'clause ~w of domain ~w', [I, Name]).
src_text(src(File, Line), Text) :-
    format(atom(Text), '~w:~w', [File, Line]).
