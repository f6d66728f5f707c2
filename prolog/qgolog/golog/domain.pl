:- module(qgolog_golog_domain,
          [ domain_load/2,              % +File, -Domain
            domain_from_clauses/3,      % +Name, +Clauses, -Domain
            with_domain_from_clauses/4, % +Name, +Clauses, -Domain, :Goal
            domain_unload/1,            % +Domain
            domain_source/2,            % +Domain, -Source
            domain_fluents/2,           % +Domain, -Fluents
            domain_actions/2,           % +Domain, -Actions
            domain_action/2,            % +Domain, ?Action
            domain_procedure/3,         % +Domain, ?Head, -Body
            domain_procedure_source/3,  % +Domain, ?Head, -Src
            domain_senses/3,            % +Domain, ?Action, ?Fluent
            domain_sensing_action/2,    % +Domain, +Action
            domain_exog_action/2,       % +Domain, ?Action
            domain_notes/2              % +Domain, -Notes
          ]).

/** <module> Domain files: loading and validation

A domain is a module of its own holding the clauses of one domain file
(or clause list) in IndiGolog syntax, every declaration of the header of
IndiGolog's eval/eval_bat.pl:

    prim_action(A)  exog_action(A)   rules allowed: prim_action(move(X,Y)) :- col(X), col(Y).
    prim_fluent(F)  fun_fluent(F)  rel_fluent(F)  cache(F)
    causes_val(A, F, V, C)      causal_val/4 is the paper's spelling
    causes_true(A, F, C)  causes_false(A, F, C)
    poss(A, C)                  or the paper's rule form  poss(A) :- C.
    initially(F, V)
    senses(A, F)  senses(A, Outcome, F, V, C)  forget(A, F)
    proc(Head, Body)            a program, or a condition (proc(below(N), floor < N))
    sort(Values)                a sort: color([red, blue]); domain(X, color) ranges over it
    any other clause            a static predicate (col/1 ...)

The declarations are predicates of the domain module like any other, so
rule bodies may call them (`\+ initially(light(N), on)`,
`prim_action(A) :- exog_action(A)`).  Loading reads the file with
read_term/3 and asserts its clauses into a fresh module (never `user`);
every clause body is checked with SWI-Prolog's library(sandbox), the
checker of SWISH: what it proves safe may run (arithmetic, list and atom
predicates, format/3 to a string, random/3, ...), what it refuses is an
error naming file, line and goal.  Nothing is called while loading but
the fluent declarations (enumerated once), initially/2 (once per fluent)
and the heads of prim_action/1; actions are never enumerated when
loading, and their laws are compiled on first use (qgolog_golog_laws).

Also accepted:

  - directives `:- dynamic`, `:- multifile`, `:- discontiguous`,
    `:- use_module(library(...))`, `:- ensure_loaded(library(...))`,
    `:- set_prolog_flag(...)`, `:- style_check(...)`: ignored (the
    domain's predicates are dynamic clauses of its module, libraries are
    autoloaded and checked by the sandbox).  Other directives are errors.
  - clauses of IndiGolog's environments and main files (`execute/2`,
    `exog_occurs/1`, `main/0`, `indigolog/1`, and any clause whose body
    calls `ask_execute/2` or `indigolog/1`): noted with a warning naming
    file and line, and ignored.
  - a procedure that names an undeclared action or is no program: a
    warning naming file and line; the procedure is an error only if it
    is run (qgolog_golog_program raises it then).

Fluent declarations are enumerated when loading: a ground solution is a
fluent of the state's value vector; a solution with unbound arguments
(`prim_fluent(said(_))`) declares an open fluent family, whose instances
are made when laws or programs name them.  A fluent without an initial
value is unknown (qgolog_golog_state).  The tables the loader builds live
in the domain module under names starting with `$golog_`, which domain
files may not use.
*/

:- use_module(library(error)).
:- use_module(library(modules), [in_temporary_module/3]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(sandbox), [safe_goal/1]).
:- use_module(library(solution_sequences), [distinct/2]).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/laws)).
:- use_module(library(qgolog/golog/program)).

:- multifile prolog:message//1.
:- multifile domain_items_expansion/2.

%!  domain_items_expansion(+Items0:list, -Items:list) is semidet.
%
%   Hook for higher layers (qgolog_qbelief_graded): rewrite the items
%   `item(Term, src(File, Line))` of a domain before they are loaded,
%   replacing declarations the engine does not know by ordinary ones.
%   The first clause that succeeds is used; errors it raises should be
%   located (`qgolog(at(Src, What))`).  The engine defines no clause.

%!  domain_load(+File, -Domain:atom) is det.
%
%   Load the domain file File into a fresh module Domain and validate it.
%
%   @error qgolog(no_domain_file(File)) if File cannot be read;
%   qgolog(load_exhausted(File, How)) if loading does not end within
%   5,000,000 inferences or exhausts a resource (How);
%   qgolog(at(src(File, Line), What)) for a bad clause, naming its line.

domain_load(File, Domain) :-
    must_be(text, File),
    (   absolute_file_name(File, Abs,
                           [ access(read), file_errors(fail) ]),
        exists_file(Abs)
    ->  true
    ;   throw(error(qgolog(no_domain_file(File)), _))
    ),
    file_base_name(Abs, Base0),
    file_name_extension(Base, _, Base0),
    setup_call_cleanup(
        open(Abs, read, In),
        read_items(In, File, Items),
        close(In)),
    load_inference_limit(Limit),
    catch(call_with_inference_limit(build_domain(Base, Items, Domain), Limit, R),
          error(resource_error(Which), _),
          throw(error(qgolog(load_exhausted(File, resource(Which))), _))),
    (   R == inference_limit_exceeded
    ->  throw(error(qgolog(load_exhausted(File, inferences(Limit))), _))
    ;   true
    ).

%   Loading calls the fluent declarations, initially/2 and the static
%   predicates they use; one that loops or enumerates without end must
%   end the load with an error, not hang it or overflow the stacks.  The
%   shipped domains need < 100,000.
load_inference_limit(5_000_000).

read_items(In, File, Items) :-
    catch(read_term(In, Term,
                    [ term_position(Pos), syntax_errors(error),
                      variable_names(_) ]),
          error(syntax_error(What), Context),
          syntax_error(File, What, Context)),
    (   Term == end_of_file
    ->  Items = []
    ;   stream_position_data(line_count, Pos, Line),
        Items = [item(Term, src(File, Line))|Items1],
        read_items(In, File, Items1)
    ).

syntax_error(File, What, Context) :-
    (   Context = stream(_, Line, _, _)
    ->  true
    ;   Context = file(_, Line, _, _)
    ->  true
    ;   Line = '?'
    ),
    syntax_error_text(What, Text),
    throw(error(qgolog(at(src(File, Line), syntax_error(Text))), _)).

%   syntax_error_text(+What, -Text): SWI-Prolog's own wording.

syntax_error_text(What, Text) :-
    (   catch(phrase('$messages':syntax_error(What), Lines), _, fail)
    ->  with_output_to(string(Text0),
                       print_message_lines(current_output, '', Lines)),
        split_string(Text0, "", "\n. ", [Text])
    ;   format(string(Text), '~w', [What])
    ).

%!  domain_from_clauses(+Name:atom, +Clauses:list, -Domain:atom) is det.
%
%   Build a domain from Clauses (`Head` or `Head :- Body`), validated as
%   a file is.  Domain is a fresh module name made from Name.
%
%   @error qgolog(at(src(clauses(Name), I), What)) for the bad I-th clause.

domain_from_clauses(Name, Clauses, Domain) :-
    must_be(atom, Name),
    must_be(list, Clauses),
    findall(item(C, src(clauses(Name), I)), nth1(I, Clauses, C), Items),
    build_domain(Name, Items, Domain).

:- meta_predicate with_domain_from_clauses(+, +, -, 0).

%!  with_domain_from_clauses(+Name:atom, +Clauses:list, -Domain:atom,
%!                            :Goal) is semidet.
%
%   Build a domain from Clauses as domain_from_clauses/3 does, in a
%   temporary module, call Goal once with Domain bound, and destroy the
%   module afterwards, also when Goal fails or raises (a time limit in
%   the web server, say).  A long-running process that builds a domain
%   per request keeps no trace of it.

with_domain_from_clauses(Name, Clauses, Domain, Goal) :-
    must_be(atom, Name),
    must_be(list, Clauses),
    findall(item(C, src(clauses(Name), I)), nth1(I, Clauses, C), Items),
    in_temporary_module(Domain,
                        build_domain_(Domain, Name, Items),
                        once(Goal)).

%!  domain_unload(+Domain:atom) is det.
%
%   Remove all clauses of Domain but its source (domain_source/2 still
%   names the file, so an error raised by the domain and caught after
%   the unload can still be located).

domain_unload(Domain) :-
    must_be(atom, Domain),
    forall(( current_predicate(Domain:N/A),
             N/A \== '$golog_source'/1,
             functor(H, N, A),
             \+ predicate_property(Domain:H, imported_from(_))
           ),
           abolish(Domain:N/A)).

%!  domain_source(+Domain, -Source) is det.
%!  domain_fluents(+Domain, -Fluents:list) is det.
%!  domain_actions(+Domain, -Actions:list) is det.
%!  domain_action(+Domain, ?Action) is nondet.
%!  domain_procedure(+Domain, ?Head, -Body) is nondet.
%!  domain_procedure_source(+Domain, ?Head, -Src) is nondet.
%!  domain_senses(+Domain, ?Action, ?Fluent) is nondet.
%!  domain_sensing_action(+Domain, +Action) is semidet.
%!  domain_exog_action(+Domain, ?Action) is nondet.
%
%   Accessors: the file (or `clauses(Name)`) of Domain; its ground
%   fluents in standard order (open fluent families are not listed); its
%   ground primitive actions in declaration order (domain_actions/2
%   enumerates them all; domain_action/2 checks a ground Action with its
%   declaration and enumerates a partial one lazily, never all actions
%   at once); its procedures (Body as written) and where each is
%   declared (`src(File, Line)`); the senses/2 declarations; whether an
%   action senses anything (senses/2 or senses/5); the exogenous actions.

domain_source(Domain, Source) :-
    must_be(atom, Domain),
    Domain:'$golog_source'(Source).

domain_fluents(Domain, Fluents) :-
    must_be(atom, Domain),
    Domain:'$golog_fluents'(Fluents).

domain_actions(Domain, Actions) :-
    must_be(atom, Domain),
    pattern_actions(Domain, _, Actions).

domain_action(Domain, Action) :-
    must_be(atom, Domain),
    (   ground(Action)
    ->  once(bounded_call(Domain, prim_action(Action)))
    ;   pattern_action(Domain, Action)
    ).

domain_procedure(Domain, Head, Body) :-
    must_be(atom, Domain),
    bounded_call(Domain, proc(Head, Body)).

domain_procedure_source(Domain, Head, Src) :-
    must_be(atom, Domain),
    clause(Domain:proc(Head, _), _, Ref),
    Domain:'$golog_src'(Ref, Src).

domain_senses(Domain, Action, Fluent) :-
    must_be(atom, Domain),
    bounded_call(Domain, senses(Action, Fluent)).

domain_sensing_action(Domain, Action) :-
    must_be(atom, Domain),
    (   \+ \+ bounded_call(Domain, senses(Action, _))
    ->  true
    ;   \+ \+ bounded_call(Domain, senses(Action, _, _, _, _))
    ).

domain_exog_action(Domain, Action) :-
    must_be(atom, Domain),
    distinct(Action, bounded_call(Domain, exog_action(Action))).

                 /*******************************
                 *            BUILD             *
                 *******************************/

build_domain(Base, Items, Domain) :-
    fresh_domain_name(Base, Domain),
    catch(once(build_domain_(Domain, Base, Items)),
          E,
          ( domain_unload(Domain),
            throw(E)
          )).

fresh_domain_name(Base0, Domain) :-
    (   atom_codes(Base0, Cs), forall(member(C, Cs), code_type(C, csym))
    ->  Base = Base0
    ;   Base = domain
    ),
    flag(golog_domain_counter, N, N+1),
    format(atom(Domain0), 'golog_~w_~d', [Base, N]),
    (   current_module(Domain0)
    ->  fresh_domain_name(Base, Domain)
    ;   Domain = Domain0
    ).

build_domain_(M, _Base, Items0) :-
    (   domain_items_expansion(Items0, Items1)
    ->  Items = Items1
    ;   Items = Items0
    ),
    set_module(M:base(system)),
    (   module_property(M, class(temporary))
    ->  true
    ;   set_module(M:class(user))
    ),
    forall(table_predicate(N/A), dynamic(M:N/A)),
    forall(declaration_predicate(N/A), dynamic(M:N/A)),
    items_source(Items, Source),
    assertz(M:'$golog_source'(Source)),
    maplist(classify, Items, Classified),
    interface_notes(M, Classified),
    include(is_clause, Classified, Clauses),
    statics(M, Clauses),
    maplist(assert_item(M), Clauses),
    sort_helpers(M),
    maplist(check_body(M), Clauses),
    fluents(M),
    action_functors(M),
    proc_functors(M),
    check_declarations(M),
    procedures(M),
    initial_values(M).

%   The declarations are predicates of the domain module (so rule bodies
%   may call them: \+ initially(light(N), on), prim_action(A) :-
%   exog_action(A)); declared dynamic so that one a file does not use
%   simply has no clauses.

declaration_predicate(prim_action/1).
declaration_predicate(exog_action/1).
declaration_predicate(prim_fluent/1).
declaration_predicate(fun_fluent/1).
declaration_predicate(rel_fluent/1).
declaration_predicate(cache/1).
declaration_predicate(senses/2).
declaration_predicate(senses/5).
declaration_predicate(forget/2).
declaration_predicate(poss/2).
declaration_predicate(initially/2).
declaration_predicate(causes_val/4).
declaration_predicate(causal_val/4).
declaration_predicate(causes_true/3).
declaration_predicate(causes_false/3).
declaration_predicate(proc/2).

table_predicate('$golog_static'/2).
table_predicate('$golog_src'/2).
table_predicate('$golog_source'/1).
table_predicate('$golog_note'/2).
table_predicate('$golog_fluents'/1).
table_predicate('$golog_fluent'/2).
table_predicate('$golog_fluent_functor'/3).
table_predicate('$golog_open_fluent'/2).
table_predicate('$golog_open_initial'/2).
table_predicate('$golog_maybe_unknown'/1).
table_predicate('$golog_action'/2).
table_predicate('$golog_next_action'/1).
table_predicate('$golog_pattern'/2).
table_predicate('$golog_action_functor'/2).
table_predicate('$golog_exog_functor'/2).
table_predicate('$golog_proc_functor'/2).
table_predicate('$golog_proc'/2).
table_predicate('$golog_poss'/2).
table_predicate('$golog_effects'/3).
table_predicate('$golog_pattern_ids'/2).
table_predicate('$golog_pattern_large'/1).
table_predicate('$golog_initial'/1).
table_predicate('$golog_cond'/3).
table_predicate('$golog_cond_known'/2).
table_predicate('$golog_safe_pred'/2).

items_source([item(_, src(clauses(Name), _))|_], clauses(Name)) :- !.
items_source([item(_, src(File, _))|_], File) :- !.
items_source([], none).

is_clause(clause(_, _, _)).

%   classify(+Item, -Classified): clause(Head, Body, Src), note(Src, What)
%   for what is ignored with a note, or nothing (an accepted directive).

classify(item(T, Src), _) :-
    var(T),
    !,
    at(Src, bad_clause(T)).
classify(item((:- D), Src), C) :- !,
    directive(D, Src, C).
classify(item((?- D), Src), C) :- !,
    directive(D, Src, C).
classify(item((_ --> _), Src), _) :- !,
    at(Src, grammar_rule).
classify(item(T, Src), C) :-
    clause_parts(T, H, B),
    (   \+ callable(H)
    ->  at(Src, bad_clause(T))
    ;   var(B)
    ->  at(Src, variable_goal)
    ;   \+ callable(B)
    ->  at(Src, bad_clause(T))
    ;   H = _:_
    ->  at(Src, qualified_head(H))
    ;   functor(H, N, _),
        sub_atom(N, 0, _, _, '$golog')
    ->  at(Src, reserved(N))
    ;   interface_clause(H, B)
    ->  functor(H, N, A),
        C = note(Src, interface_clause(N/A))
    ;   H = poss(A), B \== true
    ->  C = clause(poss(A, B), true, Src)
    ;   C = clause(H, B, Src)
    ).

clause_parts((H :- B), H, B) :- !.
clause_parts(H, H, true).

%   Directives users put in domain files.  They are accepted and ignored:
%   predicates of a domain are dynamic clauses of its module anyway
%   (dynamic, multifile, discontiguous), library predicates are reached
%   through autoloading and checked by library(sandbox) (use_module,
%   ensure_loaded of a library), and flags and style checks do not
%   change how QGolog reads the file.

directive(D, Src, _) :-
    var(D),
    !,
    at(Src, directive(D)).
directive(D, Src, C) :-
    (   accepted_directive(D)
    ->  C = none
    ;   at(Src, directive(D))
    ).

accepted_directive(dynamic(_)).
accepted_directive(multifile(_)).
accepted_directive(discontiguous(_)).
accepted_directive(use_module(library(_))).
accepted_directive(use_module(library(_), _)).
accepted_directive(ensure_loaded(library(_))).
accepted_directive(set_prolog_flag(_, _)).
accepted_directive(style_check(_)).

%   Clauses of IndiGolog's environments and main files: QGolog runs the
%   program itself, so these are noted and ignored.

interface_clause(H, _) :-
    functor(H, N, A),
    interface_predicate(N/A),
    !.
interface_clause(_, B) :-
    body_calls(B, G),
    functor(G, N, A),
    interface_call(N/A),
    !.

interface_predicate(execute/2).
interface_predicate(exog_occurs/1).
interface_predicate(indigolog/0).
interface_predicate(indigolog/1).
interface_predicate(main/0).
interface_predicate(main/1).
interface_predicate(initialize/1).
interface_predicate(finalize/1).
interface_predicate(simulator/2).
interface_predicate(actionNum/2).
interface_predicate(simulate_sensing/1).
interface_predicate(translate_sensing/3).
interface_predicate(translate_exog/2).
interface_predicate(progress_params/3).
interface_predicate(sensing/2).

interface_call(ask_execute/2).
interface_call(ask_exog/1).
interface_call(indigolog/0).
interface_call(indigolog/1).
interface_call(indixeq/3).
interface_call(exog_occurs/1).
interface_call(execute/2).

body_calls(B, _) :-
    var(B),
    !,
    fail.
body_calls(B, G) :-
    control(B, Gs),
    !,
    member(B1, Gs),
    body_calls(B1, G).
body_calls(B, B).

control((A, B), [A, B]).
control((A ; B), [A, B]).
control((A -> B), [A, B]).
control((A *-> B), [A, B]).
control(\+ A, [A]).
control(findall(_, G, _), [G]).
control(forall(A, B), [A, B]).
control(call(G), [G]).
control(once(G), [G]).

%   The static predicates of the domain: every predicate it defines, and
%   the declarations.

statics(M, Clauses) :-
    findall(N/A, ( member(clause(H, _, _), Clauses),
                   functor(H, N, A) ),
            Own),
    findall(PI, declaration_predicate(PI), Decls),
    append(Own, Decls, All0),
    sort(All0, All),
    forall(member(N/A, All), assertz(M:'$golog_static'(N, A))).

assert_item(M, clause(H, B, Src)) :-
    catch(assertz(M:(H :- B), Ref),
          error(permission_error(_, _, PI), _),
          at(Src, builtin_redefined(PI))),
    assertz(M:'$golog_src'(Ref, Src)).

%   IndiGolog's eval_bat defines domain/2 and getdomain/2 for sorts;
%   domain files call them in bodies (prim_action(clean(C)) :-
%   domain(C, country)).  They are added unless the file defines them.

sort_helpers(M) :-
    (   M:'$golog_static'(domain, 2)
    ->  true
    ;   assertz(M:(domain(V, D) :- qgolog_golog_eval:sort_values(M, D, L),
                                   member(V, L))),
        assertz(M:'$golog_static'(domain, 2))
    ),
    (   M:'$golog_static'(getdomain, 2)
    ->  true
    ;   assertz(M:(getdomain(D, L) :- qgolog_golog_eval:sort_values(M, D, L))),
        assertz(M:'$golog_static'(getdomain, 2))
    ).

%   Bodies may call what library(sandbox) proves safe: predicates of the
%   domain, and builtins and library predicates without side effects
%   outside the domain.

check_body(M, clause(_, B, Src)) :-
    (   B == true
    ->  true
    ;   in_src(Src, body_safe(M, B, Src))
    ).

%   A body calling a predicate the file does not define is noted (a
%   warning naming file, line and predicate) and the predicate has no
%   clauses, as for a predicate an IndiGolog main file declares dynamic
%   (controller/1 in `proc(main, mainControl(N)) :- controller(N), !.`).

body_safe(M, B, Src) :-
    catch(safe_goal(M:B), E, true),
    (   var(E)
    ->  true
    ;   E = error(existence_error(procedure, PI0), _),
        missing_predicate(PI0, N/A),
        atom(N),
        \+ M:'$golog_static'(N, A),
        \+ current_predicate(M:N/A)
    ->  dynamic(M:N/A),
        assertz(M:'$golog_static'(N, A)),
        domain_note(M, Src, undefined_predicate(N/A)),
        body_safe(M, B, Src)
    ;   sandbox_error(E, What),
        throw(error(qgolog(What), _))
    ).

%   One note per interface predicate, at its first clause.

interface_notes(M, Classified) :-
    findall(What-Src, member(note(Src, What), Classified), Pairs),
    forall(( member(What-Src, Pairs),
             \+ ( member(What-Src0, Pairs), Src0 \== Src,
                   src_before(Src0, Src) )
           ),
           (   aggregate_all(count, member(What-_, Pairs), K),
               (   K =:= 1
               ->  domain_note(M, Src, What)
               ;   What = interface_clause(PI)
               ->  domain_note(M, Src, interface_clauses(PI, K))
               ;   domain_note(M, Src, What)
               )
           )).

src_before(src(_, L0), src(_, L)) :-
    L0 @< L.

sandbox_error(error(existence_error(procedure, PI0), _), unknown_predicate(PI)) :- !,
    missing_predicate(PI0, PI).
sandbox_error(error(instantiation_error, _), variable_goal) :- !.
sandbox_error(error(permission_error(call, sandboxed, G0), _), refused(G)) :- !,
    strip_module(G0, _, G).
sandbox_error(error(Formal, _), refused(Formal)) :- !.
sandbox_error(E, refused(E)).

                 /*******************************
                 *           FLUENTS            *
                 *******************************/

%   The fluent declarations are enumerated once: their ground solutions
%   are the fluents of the value vector (standard order), a solution
%   with unbound arguments declares an open fluent family.

fluents(M) :-
    findall(F-(Kind-Src),
            ( fluent_declaration(Head, F, Kind),
              clause(M:Head, Body, Ref),
              M:'$golog_src'(Ref, Src),
              in_src(Src, bounded_call(M, Body))
            ),
            Pairs0),
    partition(ground_fluent_pair, Pairs0, Ground, Open),
    sort(1, @<, Ground, Pairs),
    pairs_keys(Pairs, Fluents),
    assertz(M:'$golog_fluents'(Fluents)),
    forall(nth1(I, Fluents, F), assertz(M:'$golog_fluent'(F, I))),
    forall(member(F-(Kind-_), Open),
           (   M:'$golog_open_fluent'(P, _), P =@= F
           ->  true
           ;   assertz(M:'$golog_open_fluent'(F, Kind))
           )),
    append(Pairs, Open, All),
    forall(( member(F-(Kind-_), All),
             functor(F, N, A)
           ),
           (   M:'$golog_fluent_functor'(N, A, _)
           ->  true
           ;   assertz(M:'$golog_fluent_functor'(N, A, Kind))
           )),
    forall(( member(F-(Kind-Src), Pairs0),
             functor(F, N, A),
             M:'$golog_fluent_functor'(N, A, Kind0),
             Kind0 \== Kind
           ),
           at(Src, fluent_kinds(N/A))).

ground_fluent_pair(F-_) :-
    ground(F).

fluent_declaration(prim_fluent(F), F, fun).
fluent_declaration(fun_fluent(F), F, fun).
fluent_declaration(rel_fluent(F), F, rel).

                 /*******************************
                 *      ACTIONS, PROCEDURES     *
                 *******************************/

%   Action functors come from the heads of prim_action/1 (a head with an
%   unbound action, prim_action(A) :- exog_action(A), is enumerated).

action_functors(M) :-
    declared_functors(M, prim_action, '$golog_action_functor'),
    declared_functors(M, exog_action, '$golog_exog_functor').

declared_functors(M, Decl, Table) :-
    Head =.. [Decl, A],
    findall(N/Ar,
            ( clause(M:Head, Body, Ref),
              M:'$golog_src'(Ref, Src),
              (   nonvar(A)
              ->  true
              ;   in_src(Src, bounded_call(M, Body)),
                  nonvar(A)
              ),
              (   callable(A)
              ->  functor(A, N, Ar)
              ;   at(Src, bad_action(A))
              )
            ),
            PIs0),
    sort(PIs0, PIs),
    forall(member(N/Ar, PIs),
           ( Fact =.. [Table, N, Ar],
             assertz(M:Fact) )).

proc_functors(M) :-
    forall(( clause(M:proc(H, _), _, Ref),
             M:'$golog_src'(Ref, Src)
           ),
           (   callable(H)
           ->  functor(H, N, A),
               (   M:'$golog_proc_functor'(N, A)
               ->  true
               ;   assertz(M:'$golog_proc_functor'(N, A))
               )
           ;   at(Src, bad_procedure_head(H))
           )).

%   Every law, precondition, initial value and sensing declaration must
%   speak of declared actions and fluents, with conditions that compile.
%   Checked on the clauses as written (nothing is grounded).

check_declarations(M) :-
    forall(declaration_clause(M, Head, Src),
           in_src(Src, check_declaration(M, Head))).

declaration_clause(M, Head, Src) :-
    member(Head, [ causes_val(_, _, _, _), causal_val(_, _, _, _),
                   causes_true(_, _, _), causes_false(_, _, _),
                   poss(_, _), initially(_, _), senses(_, _),
                   senses(_, _, _, _, _), forget(_, _), cache(_) ]),
    clause(M:Head, _, Ref),
    M:'$golog_src'(Ref, Src).

check_declaration(M, causes_val(A, F, _, C)) :-
    law_check(M, A, F, C).
check_declaration(M, causal_val(A, F, _, C)) :-
    law_check(M, A, F, C).
check_declaration(M, causes_true(A, F, C)) :-
    law_check(M, A, F, C).
check_declaration(M, causes_false(A, F, C)) :-
    law_check(M, A, F, C).
check_declaration(M, poss(A, C)) :-
    action_declared(M, A),
    condition_check(M, C).
check_declaration(M, initially(F, _)) :-
    fluent_declared(M, F),
    (   ground(F),
        \+ M:'$golog_fluent'(F, _),
        \+ open_family(M, F)
    ->  throw(error(qgolog(undeclared_fluent(F)), _))
    ;   true
    ).
check_declaration(M, senses(A, F)) :-
    action_declared(M, A),
    fluent_declared(M, F).
check_declaration(M, senses(A, _, F, _, C)) :-
    action_declared(M, A),
    fluent_declared(M, F),
    condition_check(M, C).
check_declaration(M, forget(A, F)) :-
    action_declared(M, A),
    fluent_declared(M, F).
check_declaration(M, cache(F)) :-
    fluent_declared(M, F).

law_check(M, A, F, C) :-
    action_declared(M, A),
    fluent_declared(M, F),
    condition_check(M, C).

action_declared(M, A) :-
    (   var(A)
    ->  true
    ;   callable(A),
        functor(A, N, Ar),
        (   M:'$golog_action_functor'(N, Ar)
        ;   M:'$golog_exog_functor'(N, Ar)
        ),
        !
    ->  true
    ;   throw(error(qgolog(undeclared_action(A)), _))
    ).

fluent_declared(M, F) :-
    (   var(F)
    ->  true
    ;   callable(F),
        functor(F, N, A),
        M:'$golog_fluent_functor'(N, A, _)
    ->  true
    ;   throw(error(qgolog(undeclared_fluent(F)), _))
    ).

open_family(M, F) :-
    M:'$golog_open_fluent'(P, _),
    \+ F \= P,
    !.

%   Procedures: the body of each is translated as a program once, to
%   report what is wrong with it (a warning naming file and line); a
%   faulty procedure stays in the domain and is an error only if it is
%   run.  A procedure whose body is a condition (proc(below(N), floor <
%   N)) is used as a condition and needs no program translation.

procedures(M) :-
    forall(( clause(M:proc(H, P), B, Ref),
             M:'$golog_src'(Ref, Src)
           ),
           procedure(M, H, P, B, Src)).

procedure(M, H, P, B, Src) :-
    functor(H, N, A),
    catch(( program_internal(M, P, proc(N/A), I),
            Error = none
          ),
          error(qgolog(What), C),
          located(Src, What, C, Error)),
    (   Error == none
    ->  assertz(M:('$golog_proc'(H, I) :- B))
    ;   catch(condition_check(M, P), error(qgolog(_), _), fail)
    ->  assertz(M:('$golog_proc'(H, _) :- B, throw(Error)))
    ;   Error = error(qgolog(at(Src1, What1)), _),
        domain_note(M, Src1, What1),
        assertz(M:('$golog_proc'(H, _) :- B, throw(Error)))
    ).

located(_, at(Src1, What), C, error(qgolog(at(Src1, What)), C)) :- !.
located(Src, What, C, error(qgolog(at(Src, What)), C)).

                 /*******************************
                 *        INITIAL STATE         *
                 *******************************/

initial_values(M) :-
    M:'$golog_fluents'(Fluents),
    maplist(initial_value(M), Fluents, Vs),
    unknown_value(U),
    forall(( pair_nth1(I, Fluents, F, Vs, V),
             (   V == U
             ;   forgettable(M, F)
             )
           ),
           assertz(M:'$golog_maybe_unknown'(I))),
    append(Vs, [[]], Vs1),
    Values =.. [v|Vs1],
    assertz(M:'$golog_initial'(Values)),
    assertz(M:('$golog_open_initial'(F, V) :-
                  '$golog_open_fluent'(P, _),
                  \+ F \= P,
                  !,
                  qgolog_golog_eval:bounded_call(M, initially(F, V)),
                  ground(F-V),
                  \+ '$golog_fluent'(F, _))).

%   pair_nth1(?I, +Xs, ?X, +Ys, ?Y): X and Y are the I-th elements of the
%   lists Xs and Ys of one length (in one walk, not one walk per I).
pair_nth1(I, Xs, X, Ys, Y) :-
    nth1_pair(Xs, Ys, 1, I, X, Y).

nth1_pair([X0|Xs], [Y0|Ys], I0, I, X, Y) :-
    (   I = I0, X = X0, Y = Y0
    ;   I1 is I0 + 1,
        nth1_pair(Xs, Ys, I1, I, X, Y)
    ).

%   The first initially/2 that gives F a value; none: F is unknown.

initial_value(M, F, V) :-
    unknown_value(U),
    (   clause(M:initially(F, V0), B, Ref),
        M:'$golog_src'(Ref, Src),
        in_src(Src, bounded_call(M, B))
    ->  (   ground(V0)
        ->  V = V0
        ;   at(Src, nonground_value(F, V0))
        )
    ;   V = U
    ).

forgettable(M, F) :-
    clause(M:forget(_, F0), _),
    \+ F0 \= F,
    !.

%!  domain_notes(+Domain, -Notes:list) is det.
%
%   Notes are `note(Src, What)` for what loading Domain noted and ignored
%   (interface clauses of IndiGolog environments) or found wrong in a
%   procedure that stays in the domain, in file order.  Each was also
%   printed as a warning when the domain was loaded.

domain_notes(Domain, Notes) :-
    must_be(atom, Domain),
    findall(note(Src, What), Domain:'$golog_note'(Src, What), Notes).

domain_note(M, Src, What) :-
    assertz(M:'$golog_note'(Src, What)),
    print_message(warning, qgolog_note(at(Src, What))).

                 /*******************************
                 *            ERRORS            *
                 *******************************/

%   at(+Src, +What): throw What located at Src.

at(Src, What) :-
    throw(error(qgolog(at(Src, What)), _)).

%   in_src(+Src, :Goal): run Goal; an error qgolog(What) gets located.

in_src(Src, Goal) :-
    catch(Goal, error(qgolog(What), C), relocate(Src, What, C)).

relocate(_, at(Src, What), C) :- !,
    throw(error(qgolog(at(Src, What)), C)).
relocate(Src, What, C) :-
    throw(error(qgolog(at(Src, What)), C)).

prolog:message(error(qgolog(at(Src, What0)), C)) -->
    % variables print as A, B, ... (or _), not as _12345
    { copy_term(What0, What),
      numbervars(What, 0, _, [singletons(true)]) },
    src_prefix(Src),
    (   {What = syntax_error(Text)}
    ->  [ 'syntax error: ~w.'-[Text] ]
    ;   domain_message(What)
    ->  []
    ;   prolog:message(error(qgolog(What), C))
    ->  []
    ;   [ '~p'-[What] ]
    ).
prolog:message(error(qgolog(load_exhausted(File, How)), _)) -->
    [ 'Loading the domain file ~w '-[File] ],
    exhausted(How),
    [ ': a declaration or static predicate loops or has infinitely many solutions.' ].
prolog:message(error(qgolog(no_domain_file(File)), _)) -->
    [ 'Cannot read the domain file ~w.'-[File] ].
exhausted(inferences(Limit)) -->
    [ 'did not end within ~D inferences'-[Limit] ].
exhausted(resource(Which)) -->
    [ 'ran out of ~w'-[Which] ].

src_prefix(src(clauses(Name), I)) --> !,
    [ 'clause ~w of domain ~w: '-[I, Name] ].
src_prefix(src(File, Line)) -->
    [ '~w:~w: '-[File, Line] ].

prolog:message(qgolog_note(at(Src, What0))) -->
    { copy_term(What0, What),
      numbervars(What, 0, _, [singletons(true)]) },
    src_prefix(Src),
    (   note_message(What)
    ->  []
    ;   domain_message(What)
    ->  []
    ;   prolog:message(error(qgolog(What), _))
    ->  []
    ;   [ '~p'-[What] ]
    ).

note_message(interface_clauses(PI, K)) -->
    [ 'ignored the ~D clauses of ~q (this is the first): they belong to an IndiGolog environment or main file, and QGolog runs the program itself.'-[K, PI] ].
note_message(undefined_predicate(PI)) -->
    [ 'the clause calls ~q, which the file does not define; it has no solutions here.'-[PI] ].
note_message(interface_clause(PI)) -->
    [ 'ignored the clause of ~q: it belongs to an IndiGolog environment or main file, and QGolog runs the program itself.'-[PI] ].

domain_message(directive(D)) -->
    [ 'the directive :- ~q is not allowed in a domain file (only dynamic, multifile, discontiguous, use_module or ensure_loaded of a library, set_prolog_flag and style_check are).'-[D] ].
domain_message(refused(G)) -->
    { callable(G) }, !,
    { functor(G, N, A) },
    [ 'library(sandbox) does not prove the goal ~p safe (~q), so a domain may not call it.'-[G, N/A] ].
domain_message(refused(Why)) -->
    [ 'library(sandbox) refuses the clause body (~p).'-[Why] ].
domain_message(bad_action(A)) -->
    [ '~p is not an action name.'-[A] ].
domain_message(qualified_head(H)) -->
    [ 'the clause head ~p names a module; a domain file may only define its own predicates.'-[H] ].
domain_message(grammar_rule) -->
    [ 'grammar rules are not allowed in a domain file.' ].
domain_message(bad_clause(T)) -->
    [ '~p is not a clause.'-[T] ].
domain_message(reserved(N)) -->
    [ 'names starting with $golog are reserved (~q).'-[N] ].
domain_message(builtin_redefined(PI)) -->
    [ 'the clause redefines the builtin ~q.'-[PI] ].
domain_message(fluent_kinds(PI)) -->
    [ 'the fluent ~q is declared both relational and functional.'-[PI] ].
domain_message(undeclared_action(A)) -->
    [ '~p is not a declared primitive action.'-[A] ].
domain_message(undeclared_fluent(F)) -->
    [ '~p is not a declared fluent.'-[F] ].
domain_message(bad_procedure_head(H)) -->
    [ '~p is not a procedure name.'-[H] ].
domain_message(nonground_value(F, V)) -->
    [ 'the initial value ~p of fluent ~p is not ground.'-[V, F] ].
