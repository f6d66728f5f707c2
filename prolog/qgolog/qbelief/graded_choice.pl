:- module(qgolog_qbelief_graded_choice,
          [ with_graded_model/2,        % +Model, :Goal
            graded_model_choice/3       % +ModelItems, +ConfidenceItems, -Model
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Which belief model a graded domain uses

A domain file chooses the model of its graded quantities with
`graded_model(Model)` (`paper`, the default, `interval` or
`probability`) and the confidence of the probability model's
`believed/2` and `reached/2` with `graded_confidence(C)` (0 < C =< 1,
default 1); each at most once, as a fact.  with_graded_model/2 overrides
the file's model while domains are loaded (`qgolog run --model M`): the
choice is a parameter of the load, held by the calling thread for the
duration of one goal, not domain or belief state.

The model term given to the generator (qgolog_qbelief_graded) is
`paper(_)` (its granularity bound per quantity), `interval` or
`probability(C)`.
*/

:- use_module(library(qgolog/qbelief/model), [model_check/1]).

:- multifile prolog:message//1.

:- thread_local model_override/1.
:- meta_predicate with_graded_model(+, 0).

%!  with_graded_model(+Model:atom, :Goal) is semidet.
%
%   Call Goal once, the graded domains it loads using the belief model
%   Model whatever their graded_model/1 says.  The choice is the calling
%   thread's and ends with Goal.
%
%   @error qgolog(unknown_model(Model, Names)) unless Model is a model.

with_graded_model(Model, Goal) :-
    model_check(Model),
    setup_call_cleanup(asserta(model_override(Model), Ref),
                       once(Goal),
                       erase(Ref)).

%!  graded_model_choice(+ModelItems:list, +ConfidenceItems:list, -Model) is det.
%
%   Model from the items `item(Clause, Src)` of the graded_model/1 and
%   graded_confidence/1 declarations of a domain and the override.
%
%   @error qgolog(at(Src, What)) for a rule, a second declaration, an
%   unknown model or a bad confidence.

graded_model_choice(MItems, CItems, Model) :-
    maplist(fact_item, MItems),
    maplist(fact_item, CItems),
    single_decl(MItems, graded_model),
    single_decl(CItems, graded_confidence),
    (   MItems = [item(graded_model(M0), MSrc)|_]
    ->  catch(model_check(M0), error(qgolog(What), C),
              throw(error(qgolog(at(MSrc, What)), C)))
    ;   M0 = paper
    ),
    (   model_override(M1)
    ->  Name = M1
    ;   Name = M0
    ),
    (   CItems = [item(graded_confidence(C0), CSrc)|_]
    ->  confidence_value(C0, CSrc, Conf)
    ;   Conf = 1
    ),
    model_term(Name, Conf, Model).

model_term(paper, _, paper(_)).
model_term(interval, _, interval).
model_term(probability, C, probability(C)).

fact_item(item(T, Src)) :-
    (   T = (_ :- _)
    ->  throw(error(qgolog(at(Src, graded_rule)), _))
    ;   true
    ).

single_decl(Items, Name) :-
    (   Items = [_, item(_, Src)|_]
    ->  throw(error(qgolog(at(Src, graded_twice(Name))), _))
    ;   true
    ).

confidence_value(C0, Src, C) :-
    (   number(C0), C0 > 0, C0 =< 1
    ->  (   float(C0)
        ->  C is rationalize(C0)
        ;   C = C0
        )
    ;   throw(error(qgolog(at(Src, graded_bad_confidence(C0))), _))
    ).

prolog:message(error(qgolog(graded_twice(Name)), _)) -->
    [ 'a domain declares ~w once (this is the second).'-[Name] ].
prolog:message(error(qgolog(graded_bad_confidence(C)), _)) -->
    [ 'the confidence ~p of graded_confidence must be a number above 0 and at most 1.'-[C] ].
