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
            domain_senses/3,            % +Domain, ?Action, ?Fluent
            domain_exog_action/2        % +Domain, ?Action
          ]).

/** <module> Domain files: loading and validation

A domain is a module of its own holding the declarations of one domain
file (or clause list) in IndiGolog syntax:

    prim_action(A)              (rules allowed: prim_action(move(X,Y)) :- col(X), col(Y).)
    prim_fluent(F)  fun_fluent(F)  rel_fluent(F)
    causal_val(A, F, V, C)      the paper's spelling; causes_val/4 is IndiGolog's
    causes_true(A, F, C)  causes_false(A, F, C)
    poss(A, C)                  or the paper's rule form  poss(A) :- C.
    initially(F, V)
    proc(Head, Body)
    senses(A, F)  exog_action(A)   kept for the online executor
    any other clause            a static predicate (col/1 ...)

Loading reads the file with read_term/3 and asserts the clauses into a
fresh module; nothing from the file is called except the declarations
themselves and the static predicates they use, and their bodies may only
call predicates of the file and the safe builtins of
qgolog_golog_eval:safe_builtin/1.  Directives are rejected, except
`:- discontiguous ...`, which is accepted and ignored.

Declarations must enumerate finitely many ground fluents and actions.  At
load time the loader numbers the fluents (standard order), numbers the
actions (solution order of prim_action/1), compiles every precondition and
causal law per ground action into clauses of the domain module, and builds
the initial state.  The compiled tables live in the domain module under
names starting with `$golog_`, which domain files may not use.
*/

:- use_module(library(error)).
:- use_module(library(modules), [in_temporary_module/3]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
:- use_module(library(qgolog/golog/program)).

:- multifile prolog:message//1.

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

%   Loading calls the file's declarations and static predicates; one that
%   loops or enumerates without end must end the load with an error, not
%   hang it or overflow the stacks.  The shipped domains need < 100,000.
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
%   Remove all clauses of Domain.

domain_unload(Domain) :-
    must_be(atom, Domain),
    forall(( current_predicate(Domain:N/A),
             functor(H, N, A),
             \+ predicate_property(Domain:H, imported_from(_))
           ),
           abolish(Domain:N/A)).

%!  domain_source(+Domain, -Source) is det.
%!  domain_fluents(+Domain, -Fluents:list) is det.
%!  domain_actions(+Domain, -Actions:list) is det.
%!  domain_action(+Domain, ?Action) is nondet.
%!  domain_procedure(+Domain, ?Head, -Body) is nondet.
%!  domain_senses(+Domain, ?Action, ?Fluent) is nondet.
%!  domain_exog_action(+Domain, ?Action) is nondet.
%
%   Accessors: the file (or `clauses(Name)`) of Domain, its ground fluents
%   in standard order, its ground actions in declaration order, its
%   procedures (Body as written), and the sensing and exogenous action
%   declarations kept for an online executor.

domain_source(Domain, Source) :-
    must_be(atom, Domain),
    Domain:'$golog_source'(Source).

domain_fluents(Domain, Fluents) :-
    must_be(atom, Domain),
    Domain:'$golog_fluents'(Fluents).

domain_actions(Domain, Actions) :-
    must_be(atom, Domain),
    findall(A, Domain:'$golog_action'(A, _), Actions).

domain_action(Domain, Action) :-
    must_be(atom, Domain),
    Domain:'$golog_action'(Action, _).

domain_procedure(Domain, Head, Body) :-
    must_be(atom, Domain),
    Domain:'$golog_proc_decl'(_, Head, Body, B),
    call(Domain:B).

domain_senses(Domain, Action, Fluent) :-
    must_be(atom, Domain),
    Domain:'$golog_senses'(_, Action, Fluent, B),
    call(Domain:B).

domain_exog_action(Domain, Action) :-
    must_be(atom, Domain),
    Domain:'$golog_exog'(_, Action, B),
    call(Domain:B).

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
    set_module(M:base(system)),
    (   module_property(M, class(temporary))
    ->  true
    ;   set_module(M:class(user))
    ),
    forall(table_predicate(N/A), dynamic(M:N/A)),
    items_source(Items0, Source),
    exclude(ignored_directive, Items0, Items),
    maplist(classify, Items, Classified),
    statics(Classified, Statics),
    forall(member(N/A, Statics), assertz(M:'$golog_static'(N, A))),
    maplist(check_bodies(M), Classified),
    maplist(assert_item(M), Classified, Refs0),
    exclude(==(none), Refs0, Refs),
    assertz(M:'$golog_source'(Source)),
    enumerate_fluents(M, Refs),
    enumerate_actions(M, Refs),
    check_declarations(M),
    procedures(M),
    compile_actions(M),
    initial_values(M, Source).

table_predicate('$golog_static'/2).
table_predicate('$golog_decl_src'/2).
table_predicate('$golog_source'/1).
table_predicate('$golog_fluents'/1).
table_predicate('$golog_fluent'/2).
table_predicate('$golog_fluent_functor'/3).
table_predicate('$golog_action'/2).
table_predicate('$golog_action_functor'/2).
table_predicate('$golog_law'/6).
table_predicate('$golog_poss_decl'/4).
table_predicate('$golog_init'/4).
table_predicate('$golog_proc_decl'/4).
table_predicate('$golog_proc_functor'/2).
table_predicate('$golog_proc'/2).
table_predicate('$golog_senses'/4).
table_predicate('$golog_exog'/3).
table_predicate('$golog_poss'/2).
table_predicate('$golog_effects'/3).
table_predicate('$golog_initial'/1).
table_predicate('$golog_cond'/3).
table_predicate('$golog_cond_known'/2).

items_source([item(_, src(clauses(Name), _))|_], clauses(Name)) :- !.
items_source([item(_, src(File, _))|_], File) :- !.
items_source([], none).

ignored_directive(item((:- discontiguous(_)), _)).

%   classify(+Item, -Classified): decl(Kind, Clause, Src) or static(Clause, Src).

classify(item(T, Src), _) :-
    var(T),
    !,
    at(Src, bad_clause(T)).
classify(item((:- D), Src), _) :- !,
    at(Src, directive(D)).
classify(item((?- D), Src), _) :- !,
    at(Src, directive(D)).
classify(item((_ --> _), Src), _) :- !,
    at(Src, grammar_rule).
classify(item(T, Src), C) :-
    clause_parts(T, H, B),
    (   \+ callable(H)
    ->  at(Src, bad_clause(T))
    ;   \+ callable(B)
    ->  at(Src, bad_clause(T))
    ;   functor(H, N, _),
        sub_atom(N, 0, _, _, '$golog')
    ->  at(Src, reserved(N))
    ;   H = poss(A), B \== true
    ->  C = decl(poss, poss(A, B), true, Src)
    ;   declaration(H)
    ->  C = decl(H, H, B, Src)
    ;   C = static(H, B, Src)
    ).

clause_parts((H :- B), H, B) :- !.
clause_parts(H, H, true).

declaration(prim_action(_)).
declaration(prim_fluent(_)).
declaration(fun_fluent(_)).
declaration(rel_fluent(_)).
declaration(causal_val(_, _, _, _)).
declaration(causes_val(_, _, _, _)).
declaration(causes_true(_, _, _)).
declaration(causes_false(_, _, _)).
declaration(poss(_, _)).
declaration(initially(_, _)).
declaration(proc(_, _)).
declaration(senses(_, _)).
declaration(exog_action(_)).

statics(Classified, Statics) :-
    findall(N/A, ( member(static(H, _, _), Classified),
                   functor(H, N, A) ),
            Statics0),
    findall(N/1, ( member(decl(D, _, _, _), Classified),
                   member(D-N, [ prim_action(_)-prim_action,
                                 prim_fluent(_)-prim_fluent,
                                 fun_fluent(_)-fun_fluent,
                                 rel_fluent(_)-rel_fluent ]) ),
            Decls),
    append(Statics0, Decls, All),
    sort(All, Statics).

%   Bodies may only call predicates of the domain and safe builtins.

check_bodies(M, Classified) :-
    classified_body(Classified, B, Src),
    in_src(Src, body_check(M, B)).

classified_body(decl(_, _, B, Src), B, Src).
classified_body(static(_, B, Src), B, Src).

body_check(_, G) :-
    var(G),
    !,
    throw(error(qgolog(variable_goal), _)).
body_check(M, G) :-
    control(G, Goals),
    !,
    maplist(body_check(M), Goals).
body_check(M, G) :-
    functor(G, N, A),
    (   M:'$golog_static'(N, A)
    ->  true
    ;   safe_builtin(N/A)
    ->  true
    ;   throw(error(qgolog(unknown_predicate(N/A)), _))
    ).

control((A, B), [A, B]).
control((A ; B), [A, B]).
control((A -> B), [A, B]).
control((A *-> B), [A, B]).
control(\+ A, [A]).
control(findall(_, G, _), [G]).
control(forall(A, B), [A, B]).
control(aggregate_all(_, G, _), [G]).

%   assert_item(+M, +Classified, -Ref): store the clause; Ref-Src for the
%   enumerating declarations, none otherwise.

assert_item(M, Classified, Ref) :-
    item_store(Classified, Stored, Enumerating, Src),
    in_src(Src, assert_clause(M, Stored, Ref0)),
    (   Enumerating == true
    ->  Ref = Ref0-Src,
        assertz(M:'$golog_decl_src'(Ref0, Src))
    ;   Ref = none
    ).

item_store(static(H, B, Src), (H :- B), false, Src).
item_store(decl(Decl, H, B, Src), Stored, Enumerating, Src) :-
    decl_store(Decl, H, B, Src, Stored, Enumerating).

assert_clause(M, Clause, Ref) :-
    catch(assertz(M:Clause, Ref),
          error(permission_error(_, _, PI), _),
          throw(error(qgolog(builtin_redefined(PI)), _))).

decl_store(prim_action(_), H, B, _, (H :- B), true).
decl_store(prim_fluent(_), H, B, _, (H :- B), true).
decl_store(fun_fluent(_), H, B, _, (H :- B), true).
decl_store(rel_fluent(_), H, B, _, (H :- B), true).
decl_store(causal_val(_,_,_,_), causal_val(A, F, V, C), B, Src,
           '$golog_law'(Src, A, F, V, C, B), false).
decl_store(causes_val(_,_,_,_), causes_val(A, F, V, C), B, Src,
           '$golog_law'(Src, A, F, V, C, B), false).
decl_store(causes_true(_,_,_), causes_true(A, F, C), B, Src,
           '$golog_law'(Src, A, F, true, C, B), false).
decl_store(causes_false(_,_,_), causes_false(A, F, C), B, Src,
           '$golog_law'(Src, A, F, false, C, B), false).
decl_store(poss, poss(A, C), B, Src, '$golog_poss_decl'(Src, A, C, B), false).
decl_store(poss(_,_), poss(A, C), B, Src, '$golog_poss_decl'(Src, A, C, B), false).
decl_store(initially(_,_), initially(F, V), B, Src,
           '$golog_init'(Src, F, V, B), false).
decl_store(proc(_,_), proc(H, P), B, Src, '$golog_proc_decl'(Src, H, P, B), false).
decl_store(senses(_,_), senses(A, F), B, Src, '$golog_senses'(Src, A, F, B), false).
decl_store(exog_action(_), exog_action(A), B, Src, '$golog_exog'(Src, A, B), false).

                 /*******************************
                 *     FLUENTS AND ACTIONS      *
                 *******************************/

enumerate_fluents(M, Refs) :-
    findall(F-(Kind-Src),
            ( member(Ref-Src, Refs),
              clause(M:Head, Body, Ref),
              fluent_declaration(Head, F, Kind),
              in_src(Src, call_declaration(M, Body))
            ),
            Pairs0),
    forall(( member(F-(_-Src), Pairs0), \+ ground(F) ),
           at(Src, nonground_fluent(F))),
    sort(1, @<, Pairs0, Pairs),
    pairs_keys(Pairs, Fluents),
    assertz(M:'$golog_fluents'(Fluents)),
    forall(nth1(I, Fluents, F), assertz(M:'$golog_fluent'(F, I))),
    forall(( member(F-(Kind-_), Pairs),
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

fluent_declaration(prim_fluent(F), F, fun).
fluent_declaration(fun_fluent(F), F, fun).
fluent_declaration(rel_fluent(F), F, rel).

call_declaration(M, Body) :-
    call(M:Body).

enumerate_actions(M, Refs) :-
    findall(A-Src,
            ( member(Ref-Src, Refs),
              clause(M:prim_action(A), Body, Ref),
              in_src(Src, call_declaration(M, Body))
            ),
            Pairs0),
    forall(( member(A-Src, Pairs0), \+ ground(A) ),
           at(Src, nonground_action(A))),
    pairs_keys(Pairs0, Actions0),
    list_to_set(Actions0, Actions),
    forall(nth1(I, Actions, A), assertz(M:'$golog_action'(A, I))),
    forall(( member(A, Actions), functor(A, N, Ar) ),
           (   M:'$golog_action_functor'(N, Ar)
           ->  true
           ;   assertz(M:'$golog_action_functor'(N, Ar))
           )).

%   Every law, precondition, initial value and sensing declaration must
%   speak of declared actions and fluents, with well-formed conditions.

check_declarations(M) :-
    forall(M:'$golog_law'(Src, A, F, _, C, _),
           in_src(Src, ( action_declared(M, A),
                         fluent_declared(M, F),
                         condition_check(M, C) ))),
    forall(M:'$golog_poss_decl'(Src, A, C, _),
           in_src(Src, ( action_declared(M, A),
                         condition_check(M, C) ))),
    forall(M:'$golog_init'(Src, F, _, _),
           in_src(Src, fluent_declared(M, F))),
    forall(M:'$golog_senses'(Src, A, F, _),
           in_src(Src, ( action_declared(M, A),
                         fluent_declared(M, F) ))).

action_declared(M, A) :-
    (   callable(A),
        functor(A, N, Ar),
        M:'$golog_action_functor'(N, Ar)
    ->  true
    ;   throw(error(qgolog(undeclared_action(A)), _))
    ).

fluent_declared(M, F) :-
    (   callable(F),
        functor(F, N, A),
        M:'$golog_fluent_functor'(N, A, _)
    ->  true
    ;   throw(error(qgolog(undeclared_fluent(F)), _))
    ).

procedures(M) :-
    forall(M:'$golog_proc_decl'(Src, H, _, _),
           in_src(Src, proc_head(M, H))),
    forall(M:'$golog_proc_decl'(Src, H, P, B),
           in_src(Src, proc_body(M, H, P, B))).

proc_head(M, H) :-
    (   callable(H)
    ->  functor(H, N, A),
        (   M:'$golog_proc_functor'(N, A)
        ->  true
        ;   assertz(M:'$golog_proc_functor'(N, A))
        )
    ;   throw(error(qgolog(bad_procedure_head(H)), _))
    ).

proc_body(M, H, P, B) :-
    functor(H, N, A),
    program_internal(M, P, proc(N/A), I),
    assertz(M:('$golog_proc'(H, I) :- B)).

                 /*******************************
                 *     COMPILE PER ACTION       *
                 *******************************/

compile_actions(M) :-
    forall(M:'$golog_action'(A, Id),
           compile_action(M, A, Id)).

compile_action(M, A, Id) :-
    findall(law(Src, F0, V0, C0, B), M:'$golog_law'(Src, A, F0, V0, C0, B), Laws),
    findall(Src-C, ( M:'$golog_poss_decl'(Src, A, C, B), call(M:B) ), Poss),
    (   Poss == []
    ->  throw(error(qgolog(no_precondition(A)), _))
    ;   true
    ),
    forall(member(Src-C, Poss),
           in_src(Src, compile_poss(M, Id, C))),
    findall(I-(K-law(Src, V, C)),
            ( nth1(K, Laws, law(Src, F0, V0, C0, B)),
              call(M:B),
              law_instance(M, Src, F0, V0, C0, I, V, C)
            ),
            Instances0),
    msort(Instances0, Instances1),
    pairs_values(Instances1, Instances2),
    pairs_values(Instances2, Instances),
    pairs_keys(Instances1, Is),
    maplist(compile_law(M, Vals), Is, Instances, Steps),
    effects_body(Steps, Effects, Body0),
    local_goal(M, Body0, Body),
    assertz(M:('$golog_effects'(Id, Vals, Effects) :- Body)).
law_instance(M, Src, F0, V0, C0, I, V, C) :-
    (   ground(F0)
    ->  (   M:'$golog_fluent'(F0, I)
        ->  V = V0,
            C = C0
        ;   at(Src, undeclared_fluent(F0))
        )
    ;   copy_term(F0-V0-C0, F-V-C),
        M:'$golog_fluent'(F, I)
    ).

compile_poss(M, Id, C) :-
    condition_goal(M, C, Vals, G0),
    local_goal(M, G0, G),
    assertz(M:('$golog_poss'(Id, Vals) :- G)).

%   All laws of one ground action become one clause
%
%       '$golog_effects'(Id, Vals, Effects) :-
%           ( G1 -> E0 = [I1-(V1-Src1)|E1] ; E0 = E1 ), ..., En = [].
%
%   with the laws in order of fluent index (then file order), so Effects
%   comes out sorted by fluent and progression needs no findall or sort.

compile_law(M, Vals, I, law(Src, V, C), step(G, I-(V-Src))) :-
    in_src(Src, condition_goal(M, C, Vals, G)).

effects_body([], [], true).
effects_body([step(G, E)|Steps], Effects0, (Step, Body)) :-
    Step = (   G
           ->  Effects0 = [E|Effects1]
           ;   Effects0 = Effects1
           ),
    effects_body(Steps, Effects1, Body).

                 /*******************************
                 *        INITIAL STATE         *
                 *******************************/

initial_values(M, Source) :-
    forall(( M:'$golog_init'(Src, F, _, _), ground(F),
             \+ M:'$golog_fluent'(F, _) ),
           at(Src, undeclared_fluent(F))),
    M:'$golog_fluents'(Fluents),
    maplist(initial_value(M, Source), Fluents, Vs),
    Values =.. [v|Vs],
    assertz(M:'$golog_initial'(Values)).

initial_value(M, Source, F, V) :-
    (   M:'$golog_init'(Src, F, V0, B),
        in_src(Src, call(M:B))
    ->  (   ground(V0)
        ->  V = V0
        ;   at(Src, nonground_value(F, V0))
        )
    ;   declaration_src(M, F, Src)
    ->  at(Src, no_initial_value(F))
    ;   throw(error(qgolog(at(src(Source, '?'), no_initial_value(F))), _))
    ).

declaration_src(M, F, Src) :-
    member(Head, [prim_fluent(F), fun_fluent(F), rel_fluent(F)]),
    clause(M:Head, Body, Ref),
    M:'$golog_decl_src'(Ref, Src),
    call(M:Body),
    !.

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
prolog:message(error(qgolog(no_precondition(A)), _)) -->
    [ 'Action ~q has no precondition; write poss(~q, true) if it is always possible.'-[A, A] ].

exhausted(inferences(Limit)) -->
    [ 'did not end within ~D inferences'-[Limit] ].
exhausted(resource(Which)) -->
    [ 'ran out of ~w'-[Which] ].

src_prefix(src(clauses(Name), I)) --> !,
    [ 'clause ~w of domain ~w: '-[I, Name] ].
src_prefix(src(File, Line)) -->
    [ '~w:~w: '-[File, Line] ].

domain_message(directive(D)) -->
    [ 'the directive :- ~q is not allowed in a domain file (only :- discontiguous is).'-[D] ].
domain_message(grammar_rule) -->
    [ 'grammar rules are not allowed in a domain file.' ].
domain_message(bad_clause(T)) -->
    [ '~p is not a clause.'-[T] ].
domain_message(reserved(N)) -->
    [ 'names starting with $golog are reserved (~q).'-[N] ].
domain_message(variable_goal) -->
    [ 'a clause body calls a variable; domain files may only call their own predicates.' ].
domain_message(unknown_predicate(PI)) -->
    [ 'the body calls ~q, which is neither defined in the domain nor a safe builtin.'-[PI] ].
domain_message(builtin_redefined(PI)) -->
    [ 'the clause redefines the builtin ~q.'-[PI] ].
domain_message(nonground_fluent(F)) -->
    [ 'the fluent declaration gives the non-ground fluent ~p; declarations must enumerate ground fluents.'-[F] ].
domain_message(nonground_action(A)) -->
    [ 'the action declaration gives the non-ground action ~p; declarations must enumerate ground actions.'-[A] ].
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
domain_message(no_initial_value(F)) -->
    [ 'the fluent ~p has no initial value (add initially(~p, Value)).'-[F, F] ].
