//! A recursive-descent parser (precedence climbing for binary operators) that
//! builds glsl-lang's own `ast::TranslationUnit` from the token stream of
//! glsl-lang's lexer, node for node and span for span, several times faster than
//! glsl-lang's LALR parser and with far less memory.
//!
//! It accepts the language of glsl-lang 0.8.1's grammar (`parser.lalrpop`)
//! plus four things of GLSL's own grammar that glsl-lang lacks, each built
//! from glsl-lang's node types: `invariant a, b;` (one `Invariant` declaration
//! per name), `precise a, b;` (the same nodes, whose ordinals among the
//! tree's `Invariant` declarations [`take_precise_redeclarations`] gives),
//! `invariant` among the other qualifiers in any place
//! (`single_type_qualifier`; the order is judged by `invalid-qualifier-use`),
//! and a structure's name used as a name where a type cannot stand (a member,
//! variable or parameter that hides it: `struct S { vec4 S; }`, `foo foo;`,
//! `s.S`, `Name = …`). It reproduces that parser's side effects on the shared
//! `ParseContext` at the same token: a struct's name becomes a type name, and a
//! function prototype's name goes to the type-table policy, after the token that
//! follows the construct has been lexed (the LALR parser reduces only with its
//! lookahead in hand, and the lexer reads identifiers as type names through the
//! context). A span runs from the start of a node's first token to the end of its
//! last, as `@L`/`@R` do.
//!
//! It gives up (returns `None`) on any syntax error, lexical error, span that
//! would cross files, or nesting deeper than [`MAX_DEPTH`]: the caller then runs
//! glsl-lang's parser, whose errors and recovery are the reference.

use glsl_lang::ast::{self, NodeContent};
use glsl_lang::lexer::{IdentifierContext, Token};
use glsl_lang::parse::ParseContext;
use lang_util::position::LexerPosition;

/// How deep the parser's own recursion may go (nested expressions, statements,
/// initializer lists, structs) before it hands the file to glsl-lang's parser,
/// whose stack does not grow with nesting. Real shaders stay far below.
pub const MAX_DEPTH: usize = 1_000;

thread_local! {
    /// Whether the last parse on this thread built a construct of GLSL's
    /// grammar that glsl-lang's lacks (see the module header): the
    /// equivalence test's licence for a file glsl-lang rejects.
    static BEYOND_GLSL_LANG: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// The ordinals, among the `Invariant` declarations of the last parse
    /// on this thread in source order, of those that are `precise x;`.
    static PRECISE: std::cell::RefCell<Vec<u32>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// The `precise x;` redeclarations (GLSL 4.00 §4.7) of the last successful
/// [`parse_translation_unit`] on this thread, taken: glsl-lang's tree has no
/// node for them, so each is an `Invariant` declaration, named here by its
/// ordinal among the tree's `Invariant` declarations in source order. Empty
/// after a parse that gave up.
pub fn take_precise_redeclarations() -> Vec<u32> {
    PRECISE.with(|precise| std::mem::take(&mut *precise.borrow_mut()))
}

/// Whether the last [`parse_translation_unit`] on this thread took one of
/// the constructs of GLSL's grammar that glsl-lang's parser lacks.
pub fn went_beyond_glsl_lang() -> bool {
    BEYOND_GLSL_LANG.with(std::cell::Cell::get)
}

fn beyond_glsl_lang() {
    BEYOND_GLSL_LANG.with(|flag| flag.set(true));
}

/// The parser gave up; glsl-lang's parser decides.
#[derive(Debug)]
pub struct GiveUp;

type R<T> = Result<T, GiveUp>;

type Item = (LexerPosition, Token, LexerPosition);

/// Parses a translation unit from `tokens`, which `context` drives.
pub fn parse_translation_unit<I, E>(
    tokens: I,
    context: &ParseContext,
) -> Option<ast::TranslationUnit>
where
    I: Iterator<Item = Result<Item, E>>,
{
    BEYOND_GLSL_LANG.with(|flag| flag.set(false));
    let mut parser = Parser {
        tokens,
        context,
        current: None,
        second: None,
        at_end: false,
        last_end: LexerPosition::default(),
        depth: 0,
        invariants: 0,
        precise: Vec::new(),
    };
    let unit = parser.translation_unit().ok();
    let precise = if unit.is_some() {
        std::mem::take(&mut parser.precise)
    } else {
        Vec::new()
    };
    PRECISE.with(|cell| *cell.borrow_mut() = precise);
    unit
}

struct Parser<'c, I> {
    tokens: I,
    context: &'c ParseContext,
    /// The lookahead token, once lexed.
    current: Option<Item>,
    /// The token after it, lexed only where two tokens decide (never across a
    /// point where the context changes).
    second: Option<Item>,
    at_end: bool,
    /// The end of the last token consumed: every node's `@R`.
    last_end: LexerPosition,
    depth: usize,
    /// The `Invariant` declarations built so far.
    invariants: u32,
    /// The ordinals of those that are `precise x;`.
    precise: Vec<u32>,
}

enum DeclarationOrDefinition {
    Declaration(ast::Declaration),
    Definition(ast::FunctionDefinition),
    /// `invariant a, b, c;` (or `precise a, b, c;`): one `Invariant`
    /// declaration per name, each spanning the whole list (glsl-lang's tree
    /// has one name per declaration). Only at file scope.
    Invariants(Vec<ast::Declaration>),
}

/// `items` without spare capacity: a vector grown by pushes keeps room for
/// at least four elements, and glsl-lang's nodes are large (a statement is
/// about 400 bytes), so that spare room was a third of a big file's tree.
fn tight<T>(mut items: Vec<T>) -> Vec<T> {
    items.shrink_to_fit();
    items
}

fn is_qualifier_start(token: &Token) -> bool {
    matches!(
        token,
        Token::Const
            | Token::InOut
            | Token::In
            | Token::Out
            | Token::Centroid
            | Token::Patch
            | Token::Sample
            | Token::Uniform
            | Token::Buffer
            | Token::Shared
            | Token::Coherent
            | Token::Volatile
            | Token::Restrict
            | Token::ReadOnly
            | Token::WriteOnly
            | Token::Attribute
            | Token::Varying
            | Token::Subroutine
            | Token::Layout
            | Token::HighPrecision
            | Token::MediumPrecision
            | Token::LowPrecision
            | Token::Smooth
            | Token::Flat
            | Token::NoPerspective
            | Token::Precise
            | Token::Invariant
    )
}

fn is_type_start(token: &Token) -> bool {
    matches!(token, Token::TypeName(_) | Token::Struct) || builtin_type(token).is_some()
}

fn storage_qualifier(token: &Token) -> Option<ast::StorageQualifierData> {
    use ast::StorageQualifierData as S;
    Some(match token {
        Token::Const => S::Const,
        Token::InOut => S::InOut,
        Token::In => S::In,
        Token::Out => S::Out,
        Token::Centroid => S::Centroid,
        Token::Patch => S::Patch,
        Token::Sample => S::Sample,
        Token::Uniform => S::Uniform,
        Token::Buffer => S::Buffer,
        Token::Shared => S::Shared,
        Token::Coherent => S::Coherent,
        Token::Volatile => S::Volatile,
        Token::Restrict => S::Restrict,
        Token::ReadOnly => S::ReadOnly,
        Token::WriteOnly => S::WriteOnly,
        Token::Attribute => S::Attribute,
        Token::Varying => S::Varying,
        _ => return None,
    })
}

fn precision_qualifier(token: &Token) -> Option<ast::PrecisionQualifierData> {
    use ast::PrecisionQualifierData as P;
    Some(match token {
        Token::HighPrecision => P::High,
        Token::MediumPrecision => P::Medium,
        Token::LowPrecision => P::Low,
        _ => return None,
    })
}

fn interpolation_qualifier(token: &Token) -> Option<ast::InterpolationQualifierData> {
    use ast::InterpolationQualifierData as I;
    Some(match token {
        Token::Smooth => I::Smooth,
        Token::Flat => I::Flat,
        Token::NoPerspective => I::NoPerspective,
        _ => return None,
    })
}

fn unary_operator(token: &Token) -> Option<ast::UnaryOpData> {
    use ast::UnaryOpData as U;
    Some(match token {
        Token::Plus => U::Add,
        Token::Dash => U::Minus,
        Token::Bang => U::Not,
        Token::Tilde => U::Complement,
        Token::IncOp => U::Inc,
        Token::DecOp => U::Dec,
        _ => return None,
    })
}

fn assignment_operator(token: &Token) -> Option<ast::AssignmentOpData> {
    use ast::AssignmentOpData as A;
    Some(match token {
        Token::Equal => A::Equal,
        Token::MulAssign => A::Mult,
        Token::DivAssign => A::Div,
        Token::ModAssign => A::Mod,
        Token::AddAssign => A::Add,
        Token::SubAssign => A::Sub,
        Token::LeftAssign => A::LShift,
        Token::RightAssign => A::RShift,
        Token::AndAssign => A::And,
        Token::XorAssign => A::Xor,
        Token::OrAssign => A::Or,
        _ => return None,
    })
}

/// A binary operator and its precedence (higher binds tighter); all are left-associative.
fn binary_operator(token: &Token) -> Option<(ast::BinaryOpData, u8)> {
    use ast::BinaryOpData as B;
    Some(match token {
        Token::OrOp => (B::Or, 1),
        Token::XorOp => (B::Xor, 2),
        Token::AndOp => (B::And, 3),
        Token::VerticalBar => (B::BitOr, 4),
        Token::Caret => (B::BitXor, 5),
        Token::Ampersand => (B::BitAnd, 6),
        Token::EqOp => (B::Equal, 7),
        Token::NeOp => (B::NonEqual, 7),
        Token::LeftAngle => (B::Lt, 8),
        Token::RightAngle => (B::Gt, 8),
        Token::LeOp => (B::Lte, 8),
        Token::GeOp => (B::Gte, 8),
        Token::LeftOp => (B::LShift, 9),
        Token::RightOp => (B::RShift, 9),
        Token::Plus => (B::Add, 10),
        Token::Dash => (B::Sub, 10),
        Token::Star => (B::Mult, 11),
        Token::Slash => (B::Div, 11),
        Token::Percent => (B::Mod, 11),
        _ => return None,
    })
}

// Generated from glsl-lang 0.8.1's grammar (`type_specifier_non_struct`).
fn builtin_type(token: &Token) -> Option<ast::TypeSpecifierNonArrayData> {
    use ast::TypeSpecifierNonArrayData as T;
    Some(match token {
        Token::Void => T::Void,
        Token::Bool => T::Bool,
        Token::Int => T::Int,
        Token::UInt => T::UInt,
        Token::Float => T::Float,
        Token::Double => T::Double,
        Token::Vec2 => T::Vec2,
        Token::Vec3 => T::Vec3,
        Token::Vec4 => T::Vec4,
        Token::DVec2 => T::DVec2,
        Token::DVec3 => T::DVec3,
        Token::DVec4 => T::DVec4,
        Token::BVec2 => T::BVec2,
        Token::BVec3 => T::BVec3,
        Token::BVec4 => T::BVec4,
        Token::IVec2 => T::IVec2,
        Token::IVec3 => T::IVec3,
        Token::IVec4 => T::IVec4,
        Token::UVec2 => T::UVec2,
        Token::UVec3 => T::UVec3,
        Token::UVec4 => T::UVec4,
        Token::Mat2 => T::Mat2,
        Token::Mat3 => T::Mat3,
        Token::Mat4 => T::Mat4,
        Token::Mat2x2 => T::Mat22,
        Token::Mat2x3 => T::Mat23,
        Token::Mat2x4 => T::Mat24,
        Token::Mat3x2 => T::Mat32,
        Token::Mat3x3 => T::Mat33,
        Token::Mat3x4 => T::Mat34,
        Token::Mat4x2 => T::Mat42,
        Token::Mat4x3 => T::Mat43,
        Token::Mat4x4 => T::Mat44,
        Token::DMat2 => T::DMat2,
        Token::DMat3 => T::DMat3,
        Token::DMat4 => T::DMat4,
        Token::DMat2x2 => T::DMat22,
        Token::DMat2x3 => T::DMat23,
        Token::DMat2x4 => T::DMat24,
        Token::DMat3x2 => T::DMat32,
        Token::DMat3x3 => T::DMat33,
        Token::DMat3x4 => T::DMat34,
        Token::DMat4x2 => T::DMat42,
        Token::DMat4x3 => T::DMat43,
        Token::DMat4x4 => T::DMat44,
        Token::Sampler1D => T::Sampler1D,
        Token::Image1D => T::Image1D,
        Token::Sampler2D => T::Sampler2D,
        Token::Image2D => T::Image2D,
        Token::Sampler3D => T::Sampler3D,
        Token::Image3D => T::Image3D,
        Token::SamplerCube => T::SamplerCube,
        Token::ImageCube => T::ImageCube,
        Token::Sampler2DRect => T::Sampler2DRect,
        Token::Image2DRect => T::Image2DRect,
        Token::Sampler1DArray => T::Sampler1DArray,
        Token::Image1DArray => T::Image1DArray,
        Token::Sampler2DArray => T::Sampler2DArray,
        Token::Image2DArray => T::Image2DArray,
        Token::SamplerBuffer => T::SamplerBuffer,
        Token::ImageBuffer => T::ImageBuffer,
        Token::Sampler2DMs => T::Sampler2DMs,
        Token::Image2DMs => T::Image2DMs,
        Token::Sampler2DMsArray => T::Sampler2DMsArray,
        Token::Image2DMsArray => T::Image2DMsArray,
        Token::SamplerCubeArray => T::SamplerCubeArray,
        Token::ImageCubeArray => T::ImageCubeArray,
        Token::Sampler1DShadow => T::Sampler1DShadow,
        Token::Sampler2DShadow => T::Sampler2DShadow,
        Token::Sampler2DRectShadow => T::Sampler2DRectShadow,
        Token::Sampler1DArrayShadow => T::Sampler1DArrayShadow,
        Token::Sampler2DArrayShadow => T::Sampler2DArrayShadow,
        Token::SamplerCubeShadow => T::SamplerCubeShadow,
        Token::SamplerCubeArrayShadow => T::SamplerCubeArrayShadow,
        Token::ISampler1D => T::ISampler1D,
        Token::IImage1D => T::IImage1D,
        Token::ISampler2D => T::ISampler2D,
        Token::IImage2D => T::IImage2D,
        Token::ISampler3D => T::ISampler3D,
        Token::IImage3D => T::IImage3D,
        Token::ISamplerCube => T::ISamplerCube,
        Token::IImageCube => T::IImageCube,
        Token::ISampler2DRect => T::ISampler2DRect,
        Token::IImage2DRect => T::IImage2DRect,
        Token::ISampler1DArray => T::ISampler1DArray,
        Token::IImage1DArray => T::IImage1DArray,
        Token::ISampler2DArray => T::ISampler2DArray,
        Token::IImage2DArray => T::IImage2DArray,
        Token::ISamplerBuffer => T::ISamplerBuffer,
        Token::IImageBuffer => T::IImageBuffer,
        Token::ISampler2DMs => T::ISampler2DMs,
        Token::IImage2DMs => T::IImage2DMs,
        Token::ISampler2DMsArray => T::ISampler2DMsArray,
        Token::IImage2DMsArray => T::IImage2DMsArray,
        Token::ISamplerCubeArray => T::ISamplerCubeArray,
        Token::IImageCubeArray => T::IImageCubeArray,
        Token::AtomicUInt => T::AtomicUInt,
        Token::USampler1D => T::USampler1D,
        Token::UImage1D => T::UImage1D,
        Token::USampler2D => T::USampler2D,
        Token::UImage2D => T::UImage2D,
        Token::USampler3D => T::USampler3D,
        Token::UImage3D => T::UImage3D,
        Token::USamplerCube => T::USamplerCube,
        Token::UImageCube => T::UImageCube,
        Token::USampler2DRect => T::USampler2DRect,
        Token::UImage2DRect => T::UImage2DRect,
        Token::USampler1DArray => T::USampler1DArray,
        Token::UImage1DArray => T::UImage1DArray,
        Token::USampler2DArray => T::USampler2DArray,
        Token::UImage2DArray => T::UImage2DArray,
        Token::USamplerBuffer => T::USamplerBuffer,
        Token::UImageBuffer => T::UImageBuffer,
        Token::USampler2DMs => T::USampler2DMs,
        Token::UImage2DMs => T::UImage2DMs,
        Token::USampler2DMsArray => T::USampler2DMsArray,
        Token::UImage2DMsArray => T::UImage2DMsArray,
        Token::USamplerCubeArray => T::USamplerCubeArray,
        Token::UImageCubeArray => T::UImageCubeArray,
        Token::Texture1D => T::Texture1D,
        Token::Texture2D => T::Texture2D,
        Token::Texture3D => T::Texture3D,
        Token::TextureCube => T::TextureCube,
        Token::Texture2DRect => T::Texture2DRect,
        Token::Texture1DArray => T::Texture1DArray,
        Token::Texture2DArray => T::Texture2DArray,
        Token::TextureBuffer => T::TextureBuffer,
        Token::Texture2DMs => T::Texture2DMs,
        Token::Texture2DMsArray => T::Texture2DMsArray,
        Token::TextureCubeArray => T::TextureCubeArray,
        Token::ITexture1D => T::ITexture1D,
        Token::ITexture2D => T::ITexture2D,
        Token::ITexture3D => T::ITexture3D,
        Token::ITextureCube => T::ITextureCube,
        Token::ITexture2DRect => T::ITexture2DRect,
        Token::ITexture1DArray => T::ITexture1DArray,
        Token::ITexture2DArray => T::ITexture2DArray,
        Token::ITextureBuffer => T::ITextureBuffer,
        Token::ITexture2DMs => T::ITexture2DMs,
        Token::ITexture2DMsArray => T::ITexture2DMsArray,
        Token::ITextureCubeArray => T::ITextureCubeArray,
        Token::Sampler => T::Sampler,
        Token::SamplerShadow => T::SamplerShadow,
        Token::SubpassInput => T::SubpassInput,
        Token::ISubpassInput => T::ISubpassInput,
        Token::USubpassInput => T::USubpassInput,
        Token::SubpassInputMs => T::SubpassInputMs,
        Token::ISubpassInputMs => T::ISubpassInputMs,
        Token::USubpassInputMs => T::USubpassInputMs,
        _ => return None,
    })
}

impl<I, E> Parser<'_, I>
where
    I: Iterator<Item = Result<Item, E>>,
{
    // ---- tokens ----

    fn lex(&mut self) -> R<Option<Item>> {
        if self.at_end {
            return Ok(None);
        }
        match self.tokens.next() {
            Some(Ok(item)) => Ok(Some(item)),
            Some(Err(_)) => Err(GiveUp),
            None => {
                self.at_end = true;
                Ok(None)
            }
        }
    }

    fn fill(&mut self) -> R<()> {
        if self.current.is_none() {
            self.current = match self.second.take() {
                Some(item) => Some(item),
                None => self.lex()?,
            };
        }
        Ok(())
    }

    fn peek(&mut self) -> R<Option<&Token>> {
        self.fill()?;
        Ok(self.current.as_ref().map(|(_, token, _)| token))
    }

    /// The token after the lookahead.
    fn peek_second(&mut self) -> R<Option<&Token>> {
        self.fill()?;
        if self.current.is_some() && self.second.is_none() {
            self.second = self.lex()?;
        }
        Ok(self.second.as_ref().map(|(_, token, _)| token))
    }

    fn at(&mut self, expected: &Token) -> R<bool> {
        Ok(self.peek()? == Some(expected))
    }

    /// The start of the lookahead token: the `@L` of the node it begins.
    fn start(&mut self) -> R<LexerPosition> {
        self.fill()?;
        self.current
            .as_ref()
            .map(|(start, _, _)| *start)
            .ok_or(GiveUp)
    }

    fn bump(&mut self) -> R<Item> {
        self.fill()?;
        let item = self.current.take().ok_or(GiveUp)?;
        self.last_end = item.2;
        Ok(item)
    }

    fn eat(&mut self, expected: &Token) -> R<bool> {
        if self.at(expected)? {
            self.bump()?;
            Ok(true)
        } else {
            Ok(false)
        }
    }

    fn expect(&mut self, expected: &Token) -> R<()> {
        if self.eat(expected)? {
            Ok(())
        } else {
            Err(GiveUp)
        }
    }

    /// `content` spanned from `start` to the end of the last token consumed. The
    /// LALR parser panics on a span whose ends lie in different files or run
    /// backwards; here that gives up, so that the caller sees the same.
    fn node<T: NodeContent>(&self, content: T, start: LexerPosition) -> R<ast::Node<T>> {
        let end = self.last_end;
        if start.source_id != end.source_id || start.offset > end.offset {
            return Err(GiveUp);
        }
        Ok(content.spanned(start, end))
    }

    fn nested<T>(&mut self, parse: impl FnOnce(&mut Self) -> R<T>) -> R<T> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(GiveUp);
        }
        let result = parse(self);
        self.depth -= 1;
        result
    }

    /// A name. A struct's name is lexed as a type name everywhere after its
    /// declaration, but GLSL lets a variable, member or parameter of an inner
    /// scope take it (`foo foo;`, `struct S { vec4 S; }`, `s.S`): where only a
    /// name can stand, a type name is one.
    fn identifier(&mut self) -> R<ast::Identifier> {
        let start = self.start()?;
        match self.bump()? {
            (_, Token::Identifier(name), _) => self.node(ast::IdentifierData(name), start),
            (_, Token::TypeName(name), _) if self.context.is_type_name(&name) => {
                beyond_glsl_lang();
                self.node(ast::IdentifierData(name), start)
            }
            _ => Err(GiveUp),
        }
    }

    /// Whether the lookahead is a user structure's name (an extension's
    /// builtin type, `float16_t`, is lexed as a type name too, and names
    /// nothing else).
    fn at_struct_name(&mut self) -> R<bool> {
        let context = self.context;
        Ok(matches!(self.peek()?, Some(Token::TypeName(name)) if context.is_type_name(name)))
    }

    fn at_identifier(&mut self) -> R<bool> {
        Ok(matches!(self.peek()?, Some(Token::Identifier(_))))
    }

    /// Whether a declarator's name follows (after a type, where a type name
    /// can only be a name).
    fn at_declarator_name(&mut self) -> R<bool> {
        Ok(self.at_identifier()? || self.at_struct_name()?)
    }

    // ---- translation unit and declarations ----

    fn translation_unit(&mut self) -> R<ast::TranslationUnit> {
        let mut declarations = Vec::new();
        while self.peek()?.is_some() {
            let start = self.start()?;
            if self.eat(&Token::Semicolon)? {
                continue;
            }
            let declaration = match self.declaration_or_definition(true)? {
                DeclarationOrDefinition::Declaration(declaration) => {
                    ast::ExternalDeclarationData::Declaration(declaration)
                }
                DeclarationOrDefinition::Definition(definition) => {
                    ast::ExternalDeclarationData::FunctionDefinition(definition)
                }
                DeclarationOrDefinition::Invariants(list) => {
                    for declaration in list {
                        let external = ast::ExternalDeclarationData::Declaration(declaration);
                        declarations.push(self.node(external, start)?);
                    }
                    continue;
                }
            };
            declarations.push(self.node(declaration, start)?);
        }
        Ok(ast::TranslationUnit(tight(declarations)))
    }

    fn declaration(&mut self) -> R<ast::Declaration> {
        match self.declaration_or_definition(false)? {
            DeclarationOrDefinition::Declaration(declaration) => Ok(declaration),
            DeclarationOrDefinition::Definition(_) | DeclarationOrDefinition::Invariants(_) => {
                Err(GiveUp)
            }
        }
    }

    fn declaration_or_definition(&mut self, allow_definition: bool) -> R<DeclarationOrDefinition> {
        let start = self.start()?;
        let token = self.peek()?.ok_or(GiveUp)?;
        if *token == Token::Precision {
            self.bump()?;
            let qualifier = self.precision_qualifier()?;
            let ty = self.type_specifier()?;
            self.expect(&Token::Semicolon)?;
            let declaration = self.node(ast::DeclarationData::Precision(qualifier, ty), start)?;
            return Ok(DeclarationOrDefinition::Declaration(declaration));
        }
        // `invariant x;`, and `precise x;` (GLSL 4.00 §4.7; the grammar's
        // `type_qualifier IDENTIFIER ;`), which glsl-lang's grammar lacks.
        let precise = match token {
            Token::Invariant => Some(false),
            Token::Precise => Some(true),
            _ => None,
        };
        if let Some(precise) = precise {
            if matches!(self.peek_second()?, Some(Token::Identifier(_))) {
                self.bump()?;
                if precise {
                    beyond_glsl_lang();
                }
                return self.redeclarations(start, precise);
            }
        }
        let token = self.peek()?.ok_or(GiveUp)?;
        let qualifier = if is_qualifier_start(token) {
            let qualifier = self.type_qualifier()?;
            if self.eat(&Token::Semicolon)? {
                let declaration = self.node(ast::DeclarationData::TypeOnly(qualifier), start)?;
                return Ok(DeclarationOrDefinition::Declaration(declaration));
            }
            if self.at_identifier()? {
                return self
                    .block(start, qualifier)
                    .map(DeclarationOrDefinition::Declaration);
            }
            Some(qualifier)
        } else {
            None
        };
        let ty = self.type_specifier()?;
        let full = self.node(ast::FullySpecifiedTypeData { qualifier, ty }, start)?;
        self.after_full_type(start, full, allow_definition)
    }

    /// The names after `invariant` or `precise` and the `;`: one `Invariant`
    /// declaration per name, those of `precise` recorded by ordinal.
    fn redeclarations(
        &mut self,
        start: LexerPosition,
        precise: bool,
    ) -> R<DeclarationOrDefinition> {
        let mut names = vec![self.identifier()?];
        while self.eat(&Token::Comma)? {
            names.push(self.identifier()?);
        }
        self.expect(&Token::Semicolon)?;
        let mut declarations = Vec::with_capacity(names.len());
        for name in names {
            if precise {
                self.precise.push(self.invariants);
            }
            self.invariants += 1;
            declarations.push(self.node(ast::DeclarationData::Invariant(name), start)?);
        }
        if declarations.len() == 1 {
            return Ok(DeclarationOrDefinition::Declaration(declarations.remove(0)));
        }
        beyond_glsl_lang();
        Ok(DeclarationOrDefinition::Invariants(declarations))
    }

    /// `qualifier name { fields } instance? ;`
    fn block(
        &mut self,
        start: LexerPosition,
        qualifier: ast::TypeQualifier,
    ) -> R<ast::Declaration> {
        let name = self.identifier()?;
        self.expect(&Token::LeftBrace)?;
        let mut fields = Vec::new();
        while !self.at(&Token::RightBrace)? {
            fields.push(self.struct_field()?);
        }
        self.bump()?;
        let identifier = if self.at_identifier()? {
            Some(self.arrayed_identifier()?)
        } else {
            None
        };
        let block = self.node(
            ast::BlockData {
                qualifier,
                name,
                fields: tight(fields),
                identifier,
            },
            start,
        )?;
        self.expect(&Token::Semicolon)?;
        self.node(ast::DeclarationData::Block(block), start)
    }

    /// What follows a fully specified type in a declaration: a prototype, a
    /// function definition (where allowed) or a list of declarators.
    fn after_full_type(
        &mut self,
        start: LexerPosition,
        full: ast::FullySpecifiedType,
        allow_definition: bool,
    ) -> R<DeclarationOrDefinition> {
        let head = if self.at_declarator_name()? {
            let name = self.identifier()?;
            if self.at(&Token::LeftParen)? {
                let prototype = self.prototype_rest(start, full, name)?;
                if self.eat(&Token::Semicolon)? {
                    // The LALR parser reduces the declaration with the next token lexed.
                    self.peek()?;
                    self.context
                        .new_identifier(&prototype.name, IdentifierContext::FunctionPrototype);
                    let declaration =
                        self.node(ast::DeclarationData::FunctionPrototype(prototype), start)?;
                    return Ok(DeclarationOrDefinition::Declaration(declaration));
                }
                if allow_definition && self.at(&Token::LeftBrace)? {
                    let statement = self.compound_statement()?;
                    let definition = self.node(
                        ast::FunctionDefinitionData {
                            prototype,
                            statement,
                        },
                        start,
                    )?;
                    return Ok(DeclarationOrDefinition::Definition(definition));
                }
                return Err(GiveUp);
            }
            let array_specifier = if self.at(&Token::LeftBracket)? {
                Some(self.array_specifier()?)
            } else {
                None
            };
            let initializer = if self.eat(&Token::Equal)? {
                Some(self.initializer()?)
            } else {
                None
            };
            ast::SingleDeclarationData {
                ty: full,
                name: Some(name),
                array_specifier,
                initializer,
            }
        } else {
            ast::SingleDeclarationData {
                ty: full,
                name: None,
                array_specifier: None,
                initializer: None,
            }
        };
        let head = self.node(head, start)?;
        let mut tail = Vec::new();
        while self.eat(&Token::Comma)? {
            let item_start = self.start()?;
            let ident = self.arrayed_identifier()?;
            let initializer = if self.eat(&Token::Equal)? {
                Some(self.initializer()?)
            } else {
                None
            };
            tail.push(self.node(
                ast::SingleDeclarationNoTypeData { ident, initializer },
                item_start,
            )?);
        }
        let list = self.node(
            ast::InitDeclaratorListData {
                head,
                tail: tight(tail),
            },
            start,
        )?;
        self.expect(&Token::Semicolon)?;
        let declaration = self.node(ast::DeclarationData::InitDeclaratorList(list), start)?;
        Ok(DeclarationOrDefinition::Declaration(declaration))
    }

    /// `( parameters )` after a prototype's name.
    fn prototype_rest(
        &mut self,
        start: LexerPosition,
        ty: ast::FullySpecifiedType,
        name: ast::Identifier,
    ) -> R<ast::FunctionPrototype> {
        self.expect(&Token::LeftParen)?;
        let mut parameters = Vec::new();
        if !self.at(&Token::RightParen)? && !self.at(&Token::Comma)? {
            parameters.push(self.parameter()?);
        }
        while self.eat(&Token::Comma)? {
            parameters.push(self.parameter()?);
        }
        self.expect(&Token::RightParen)?;
        self.node(
            ast::FunctionPrototypeData {
                ty,
                name,
                parameters: tight(parameters),
            },
            start,
        )
    }

    fn parameter(&mut self) -> R<ast::FunctionParameterDeclaration> {
        let start = self.start()?;
        let qualifier = if is_qualifier_start(self.peek()?.ok_or(GiveUp)?) {
            Some(self.type_qualifier()?)
        } else {
            None
        };
        let type_start = self.start()?;
        let ty = self.type_specifier()?;
        if self.at_declarator_name()? {
            let ident = self.arrayed_identifier()?;
            let declarator = self.node(
                ast::FunctionParameterDeclaratorData { ty, ident },
                type_start,
            )?;
            self.node(
                ast::FunctionParameterDeclarationData::Named(qualifier, declarator),
                start,
            )
        } else {
            self.node(
                ast::FunctionParameterDeclarationData::Unnamed(qualifier, ty),
                start,
            )
        }
    }

    fn arrayed_identifier(&mut self) -> R<ast::ArrayedIdentifier> {
        let start = self.start()?;
        let ident = self.identifier()?;
        let array_spec = if self.at(&Token::LeftBracket)? {
            Some(self.array_specifier()?)
        } else {
            None
        };
        self.node(ast::ArrayedIdentifierData { ident, array_spec }, start)
    }

    fn array_specifier(&mut self) -> R<ast::ArraySpecifier> {
        let start = self.start()?;
        let mut dimensions = Vec::new();
        while self.at(&Token::LeftBracket)? {
            let dimension_start = self.start()?;
            self.bump()?;
            let dimension = if self.eat(&Token::RightBracket)? {
                ast::ArraySpecifierDimensionData::Unsized
            } else {
                let size = self.conditional()?;
                self.expect(&Token::RightBracket)?;
                ast::ArraySpecifierDimensionData::ExplicitlySized(Box::new(size))
            };
            dimensions.push(self.node(dimension, dimension_start)?);
        }
        self.node(
            ast::ArraySpecifierData {
                dimensions: tight(dimensions),
            },
            start,
        )
    }

    fn initializer(&mut self) -> R<ast::Initializer> {
        self.nested(|this| {
            let start = this.start()?;
            if this.eat(&Token::LeftBrace)? {
                let mut list = Vec::new();
                while !this.at(&Token::RightBrace)? {
                    list.push(this.initializer()?);
                    if !this.eat(&Token::Comma)? {
                        break;
                    }
                }
                this.expect(&Token::RightBrace)?;
                this.node(ast::InitializerData::List(tight(list)), start)
            } else {
                let value = this.assignment()?;
                this.node(ast::InitializerData::Simple(Box::new(value)), start)
            }
        })
    }

    // ---- types and qualifiers ----

    fn precision_qualifier(&mut self) -> R<ast::PrecisionQualifier> {
        let start = self.start()?;
        let (_, token, _) = self.bump()?;
        let precision = precision_qualifier(&token).ok_or(GiveUp)?;
        self.node(precision, start)
    }

    fn type_qualifier(&mut self) -> R<ast::TypeQualifier> {
        let start = self.start()?;
        let mut qualifiers = Vec::new();
        loop {
            let spec_start = self.start()?;
            let token = self.peek()?.ok_or(GiveUp)?;
            let spec = if let Some(storage) = storage_qualifier(token) {
                self.bump()?;
                let storage = self.node(storage, spec_start)?;
                ast::TypeQualifierSpecData::Storage(storage)
            } else if *token == Token::Subroutine {
                self.bump()?;
                let mut types = Vec::new();
                if self.eat(&Token::LeftParen)? {
                    if !self.at(&Token::RightParen)? && !self.at(&Token::Comma)? {
                        types.push(self.type_specifier()?);
                    }
                    while self.eat(&Token::Comma)? {
                        types.push(self.type_specifier()?);
                    }
                    self.expect(&Token::RightParen)?;
                }
                let storage = self.node(
                    ast::StorageQualifierData::Subroutine(tight(types)),
                    spec_start,
                )?;
                ast::TypeQualifierSpecData::Storage(storage)
            } else if *token == Token::Layout {
                ast::TypeQualifierSpecData::Layout(self.layout_qualifier()?)
            } else if let Some(precision) = precision_qualifier(token) {
                self.bump()?;
                ast::TypeQualifierSpecData::Precision(self.node(precision, spec_start)?)
            } else if let Some(interpolation) = interpolation_qualifier(token) {
                self.bump()?;
                ast::TypeQualifierSpecData::Interpolation(self.node(interpolation, spec_start)?)
            } else if *token == Token::Precise {
                self.bump()?;
                ast::TypeQualifierSpecData::Precise
            } else if *token == Token::Invariant {
                // GLSL's grammar takes `invariant` among the other qualifiers
                // (`single_type_qualifier`); where the order is strict,
                // `invalid-qualifier-use` judges it.
                self.bump()?;
                if !qualifiers.is_empty() {
                    beyond_glsl_lang();
                }
                ast::TypeQualifierSpecData::Invariant
            } else {
                break;
            };
            qualifiers.push(self.node(spec, spec_start)?);
        }
        if qualifiers.is_empty() {
            return Err(GiveUp);
        }
        if let [only] = qualifiers.as_slice() {
            // glsl-lang's grammar wants another qualifier after `invariant`.
            if only.content == ast::TypeQualifierSpecData::Invariant {
                beyond_glsl_lang();
            }
        }
        self.node(
            ast::TypeQualifierData {
                qualifiers: tight(qualifiers),
            },
            start,
        )
    }

    fn layout_qualifier(&mut self) -> R<ast::LayoutQualifier> {
        let start = self.start()?;
        self.expect(&Token::Layout)?;
        self.expect(&Token::LeftParen)?;
        let mut ids = Vec::new();
        if !self.at(&Token::RightParen)? && !self.at(&Token::Comma)? {
            ids.push(self.layout_qualifier_spec()?);
        }
        while self.eat(&Token::Comma)? {
            ids.push(self.layout_qualifier_spec()?);
        }
        self.expect(&Token::RightParen)?;
        self.node(ast::LayoutQualifierData { ids: tight(ids) }, start)
    }

    fn layout_qualifier_spec(&mut self) -> R<ast::LayoutQualifierSpec> {
        let start = self.start()?;
        if self.eat(&Token::Shared)? {
            return self.node(ast::LayoutQualifierSpecData::Shared, start);
        }
        let name = self.identifier()?;
        let value = if self.eat(&Token::Equal)? {
            Some(Box::new(self.conditional()?))
        } else {
            None
        };
        self.node(ast::LayoutQualifierSpecData::Identifier(name, value), start)
    }

    fn type_specifier(&mut self) -> R<ast::TypeSpecifier> {
        let start = self.start()?;
        let (token_start, token, token_end) = self.bump()?;
        let ty = if let Some(builtin) = builtin_type(&token) {
            builtin
        } else {
            match token {
                Token::TypeName(name) => {
                    let name = ast::TypeNameData(name).spanned(token_start, token_end);
                    ast::TypeSpecifierNonArrayData::TypeName(name)
                }
                Token::Struct => ast::TypeSpecifierNonArrayData::Struct(self.struct_rest(start)?),
                _ => return Err(GiveUp),
            }
        };
        let ty = self.node(ty, start)?;
        let array_specifier = if self.at(&Token::LeftBracket)? {
            Some(self.array_specifier()?)
        } else {
            None
        };
        self.node(
            ast::TypeSpecifierData {
                ty,
                array_specifier,
            },
            start,
        )
    }

    /// `name? { fields }` after `struct`.
    fn struct_rest(&mut self, start: LexerPosition) -> R<ast::StructSpecifier> {
        self.nested(|this| {
            let name = if this.at_identifier()? {
                Some(this.identifier()?)
            } else {
                None
            };
            this.expect(&Token::LeftBrace)?;
            let mut fields = Vec::new();
            while !this.at(&Token::RightBrace)? {
                fields.push(this.struct_field()?);
            }
            this.bump()?;
            // The LALR parser reduces the struct, and declares its name, with the
            // next token lexed: that token still reads the name as an identifier.
            this.peek()?;
            let name = name.map(|name| this.context.add_type_name(name));
            this.node(
                ast::StructSpecifierData {
                    name,
                    fields: tight(fields),
                },
                start,
            )
        })
    }

    fn struct_field(&mut self) -> R<ast::StructFieldSpecifier> {
        let start = self.start()?;
        let qualifier = if is_qualifier_start(self.peek()?.ok_or(GiveUp)?) {
            Some(self.type_qualifier()?)
        } else {
            None
        };
        let ty = self.type_specifier()?;
        let mut identifiers = Vec::new();
        if self.at_declarator_name()? {
            identifiers.push(self.arrayed_identifier()?);
        }
        while self.eat(&Token::Comma)? {
            identifiers.push(self.arrayed_identifier()?);
        }
        self.expect(&Token::Semicolon)?;
        self.node(
            ast::StructFieldSpecifierData {
                qualifier,
                ty,
                identifiers: tight(identifiers),
            },
            start,
        )
    }

    // ---- statements ----

    fn compound_statement(&mut self) -> R<ast::CompoundStatement> {
        let start = self.start()?;
        self.expect(&Token::LeftBrace)?;
        let mut statement_list = Vec::new();
        while !self.at(&Token::RightBrace)? {
            statement_list.push(self.statement()?);
        }
        self.bump()?;
        self.node(
            ast::CompoundStatementData {
                statement_list: tight(statement_list),
            },
            start,
        )
    }

    fn statement(&mut self) -> R<ast::Statement> {
        self.nested(Self::statement_inner)
    }

    fn statement_inner(&mut self) -> R<ast::Statement> {
        use ast::StatementData as S;
        let start = self.start()?;
        let hidden_type_name = self.at_struct_name()? && self.type_name_starts_expression()?;
        let token = self.peek()?.ok_or(GiveUp)?;
        let statement = match token {
            Token::TypeName(_) if hidden_type_name => {
                let expr = self.expr()?;
                self.expect(&Token::Semicolon)?;
                S::Expression(self.node(ast::ExprStatementData(Some(expr)), start)?)
            }
            Token::LeftBrace => {
                return Ok(self.compound_statement()?.map_spanned(S::Compound));
            }
            Token::Continue | Token::Break | Token::Discard => {
                let (_, token, _) = self.bump()?;
                self.expect(&Token::Semicolon)?;
                let jump = match token {
                    Token::Continue => ast::JumpStatementData::Continue,
                    Token::Break => ast::JumpStatementData::Break,
                    _ => ast::JumpStatementData::Discard,
                };
                S::Jump(self.node(jump, start)?)
            }
            Token::Return => {
                self.bump()?;
                let value = if self.at(&Token::Semicolon)? {
                    None
                } else {
                    Some(Box::new(self.expr()?))
                };
                self.expect(&Token::Semicolon)?;
                S::Jump(self.node(ast::JumpStatementData::Return(value), start)?)
            }
            Token::While => {
                self.bump()?;
                self.expect(&Token::LeftParen)?;
                let condition = self.condition()?;
                self.expect(&Token::RightParen)?;
                let body = self.statement()?;
                let iteration = ast::IterationStatementData::While(condition, Box::new(body));
                S::Iteration(self.node(iteration, start)?)
            }
            Token::Do => {
                self.bump()?;
                let body = self.statement()?;
                self.expect(&Token::While)?;
                self.expect(&Token::LeftParen)?;
                let condition = self.expr()?;
                self.expect(&Token::RightParen)?;
                self.expect(&Token::Semicolon)?;
                let iteration =
                    ast::IterationStatementData::DoWhile(Box::new(body), Box::new(condition));
                S::Iteration(self.node(iteration, start)?)
            }
            Token::For => {
                self.bump()?;
                self.expect(&Token::LeftParen)?;
                let init = self.for_init()?;
                let rest_start = self.start()?;
                let condition = if self.at(&Token::Semicolon)? {
                    None
                } else {
                    Some(self.condition()?)
                };
                self.expect(&Token::Semicolon)?;
                let post_expr = if self.at(&Token::RightParen)? {
                    None
                } else {
                    Some(Box::new(self.expr()?))
                };
                let rest = self.node(
                    ast::ForRestStatementData {
                        condition,
                        post_expr,
                    },
                    rest_start,
                )?;
                self.expect(&Token::RightParen)?;
                let body = self.statement()?;
                let iteration = ast::IterationStatementData::For(init, rest, Box::new(body));
                S::Iteration(self.node(iteration, start)?)
            }
            Token::Case => {
                self.bump()?;
                let value = self.expr()?;
                self.expect(&Token::Colon)?;
                S::CaseLabel(self.node(ast::CaseLabelData::Case(Box::new(value)), start)?)
            }
            Token::Default => {
                self.bump()?;
                self.expect(&Token::Colon)?;
                S::CaseLabel(self.node(ast::CaseLabelData::Def, start)?)
            }
            Token::Switch => {
                self.bump()?;
                self.expect(&Token::LeftParen)?;
                let head = self.expr()?;
                self.expect(&Token::RightParen)?;
                self.expect(&Token::LeftBrace)?;
                let mut body = Vec::new();
                while !self.at(&Token::RightBrace)? {
                    body.push(self.statement()?);
                }
                self.bump()?;
                let switch = ast::SwitchStatementData {
                    head: Box::new(head),
                    body: tight(body),
                };
                S::Switch(self.node(switch, start)?)
            }
            Token::If => {
                self.bump()?;
                self.expect(&Token::LeftParen)?;
                let cond = self.expr()?;
                self.expect(&Token::RightParen)?;
                let rest_start = self.start()?;
                let then = self.statement()?;
                let rest = if self.eat(&Token::Else)? {
                    let otherwise = self.statement()?;
                    ast::SelectionRestStatementData::Else(Box::new(then), Box::new(otherwise))
                } else {
                    ast::SelectionRestStatementData::Statement(Box::new(then))
                };
                let rest = self.node(rest, rest_start)?;
                let selection = ast::SelectionStatementData {
                    cond: Box::new(cond),
                    rest,
                };
                S::Selection(self.node(selection, start)?)
            }
            Token::Precision => S::Declaration(self.declaration()?),
            token if is_qualifier_start(token) => S::Declaration(self.declaration()?),
            token if is_type_start(token) => {
                let ty = self.type_specifier()?;
                if self.at(&Token::LeftParen)? {
                    let expr = self.expr_after_type(start, ty)?;
                    self.expect(&Token::Semicolon)?;
                    S::Expression(self.node(ast::ExprStatementData(Some(expr)), start)?)
                } else {
                    let full = self.node(
                        ast::FullySpecifiedTypeData {
                            qualifier: None,
                            ty,
                        },
                        start,
                    )?;
                    match self.after_full_type(start, full, false)? {
                        DeclarationOrDefinition::Declaration(declaration) => {
                            S::Declaration(declaration)
                        }
                        DeclarationOrDefinition::Definition(_)
                        | DeclarationOrDefinition::Invariants(_) => return Err(GiveUp),
                    }
                }
            }
            _ => {
                let expr = if self.at(&Token::Semicolon)? {
                    None
                } else {
                    Some(self.expr()?)
                };
                self.expect(&Token::Semicolon)?;
                S::Expression(self.node(ast::ExprStatementData(expr), start)?)
            }
        };
        self.node(statement, start)
    }

    /// Whether a statement that starts with a type name is an expression: the
    /// name is a variable that hides the struct (`Name = …;`, `Name.x += …;`)
    /// when what follows can follow no type (a declarator's name, `[`, `(`
    /// and `;` can).
    fn type_name_starts_expression(&mut self) -> R<bool> {
        Ok(!matches!(
            self.peek_second()?,
            None | Some(
                Token::Identifier(_)
                    | Token::TypeName(_)
                    | Token::LeftBracket
                    | Token::LeftParen
                    | Token::Semicolon
            )
        ))
    }

    fn for_init(&mut self) -> R<ast::ForInitStatement> {
        use ast::ForInitStatementData as F;
        let start = self.start()?;
        let token = self.peek()?.ok_or(GiveUp)?;
        let init = if *token == Token::Semicolon {
            self.bump()?;
            F::Expression(None)
        } else if *token == Token::Precision || is_qualifier_start(token) {
            F::Declaration(Box::new(self.declaration()?))
        } else if is_type_start(token) {
            let ty = self.type_specifier()?;
            if self.at(&Token::LeftParen)? {
                let expr = self.expr_after_type(start, ty)?;
                self.expect(&Token::Semicolon)?;
                F::Expression(Some(expr))
            } else {
                let full = self.node(
                    ast::FullySpecifiedTypeData {
                        qualifier: None,
                        ty,
                    },
                    start,
                )?;
                match self.after_full_type(start, full, false)? {
                    DeclarationOrDefinition::Declaration(declaration) => {
                        F::Declaration(Box::new(declaration))
                    }
                    DeclarationOrDefinition::Definition(_)
                    | DeclarationOrDefinition::Invariants(_) => return Err(GiveUp),
                }
            }
        } else {
            let expr = self.expr()?;
            self.expect(&Token::Semicolon)?;
            F::Expression(Some(expr))
        };
        self.node(init, start)
    }

    /// The condition of `while` and `for`: an expression, or `type name = initializer`.
    fn condition(&mut self) -> R<ast::Condition> {
        let start = self.start()?;
        let token = self.peek()?.ok_or(GiveUp)?;
        let full = if is_qualifier_start(token) {
            let qualifier = Some(self.type_qualifier()?);
            let ty = self.type_specifier()?;
            self.node(ast::FullySpecifiedTypeData { qualifier, ty }, start)?
        } else if is_type_start(token) {
            let ty = self.type_specifier()?;
            if self.at(&Token::LeftParen)? {
                let expr = self.expr_after_type(start, ty)?;
                return self.node(ast::ConditionData::Expr(expr), start);
            }
            self.node(
                ast::FullySpecifiedTypeData {
                    qualifier: None,
                    ty,
                },
                start,
            )?
        } else {
            let expr = self.expr()?;
            return self.node(ast::ConditionData::Expr(expr), start);
        };
        let name = self.identifier()?;
        self.expect(&Token::Equal)?;
        let initializer = self.initializer()?;
        self.node(
            ast::ConditionData::Assignment(Box::new(full), name, initializer),
            start,
        )
    }

    // ---- expressions ----

    fn expr(&mut self) -> R<ast::Expr> {
        self.nested(|this| {
            let start = this.start()?;
            let first = this.assignment()?;
            this.comma_rest(start, first)
        })
    }

    /// A whole expression that began with a constructor's type, already read.
    fn expr_after_type(&mut self, start: LexerPosition, ty: ast::TypeSpecifier) -> R<ast::Expr> {
        let callee = self.node(ast::FunIdentifierData::TypeSpecifier(Box::new(ty)), start)?;
        let call = self.call(start, callee)?;
        let postfix = self.postfix_rest(start, call)?;
        let first = self.assignment_after_unary(start, postfix)?;
        self.comma_rest(start, first)
    }

    fn comma_rest(&mut self, start: LexerPosition, mut expr: ast::Expr) -> R<ast::Expr> {
        while self.eat(&Token::Comma)? {
            let right = self.assignment()?;
            expr = self.node(ast::ExprData::Comma(Box::new(expr), Box::new(right)), start)?;
        }
        Ok(expr)
    }

    fn assignment(&mut self) -> R<ast::Expr> {
        self.nested(|this| {
            let start = this.start()?;
            let left = this.unary()?;
            this.assignment_after_unary(start, left)
        })
    }

    fn assignment_after_unary(&mut self, start: LexerPosition, left: ast::Expr) -> R<ast::Expr> {
        if let Some(operator) = assignment_operator(self.peek()?.ok_or(GiveUp)?) {
            let operator_start = self.start()?;
            self.bump()?;
            let operator = self.node(operator, operator_start)?;
            let right = self.assignment()?;
            return self.node(
                ast::ExprData::Assignment(Box::new(left), operator, Box::new(right)),
                start,
            );
        }
        let condition = self.binary(start, left, 0)?;
        self.conditional_rest(start, condition)
    }

    fn conditional(&mut self) -> R<ast::Expr> {
        self.nested(|this| {
            let start = this.start()?;
            let left = this.unary()?;
            let condition = this.binary(start, left, 0)?;
            this.conditional_rest(start, condition)
        })
    }

    fn conditional_rest(&mut self, start: LexerPosition, condition: ast::Expr) -> R<ast::Expr> {
        if !self.eat(&Token::Question)? {
            return Ok(condition);
        }
        let then = self.expr()?;
        self.expect(&Token::Colon)?;
        let otherwise = self.assignment()?;
        self.node(
            ast::ExprData::Ternary(Box::new(condition), Box::new(then), Box::new(otherwise)),
            start,
        )
    }

    /// Binary operators of at least `minimum` precedence after `left`, by
    /// precedence climbing: a chain of one precedence is a loop, so the
    /// recursion is bounded by the number of precedences, not by the chain.
    fn binary(&mut self, start: LexerPosition, mut left: ast::Expr, minimum: u8) -> R<ast::Expr> {
        loop {
            let Some(token) = self.peek()? else {
                return Ok(left);
            };
            let Some((operator, precedence)) = binary_operator(token) else {
                return Ok(left);
            };
            if precedence < minimum {
                return Ok(left);
            }
            let operator_start = self.start()?;
            self.bump()?;
            let operator = self.node(operator, operator_start)?;
            let right_start = self.start()?;
            let mut right = self.unary()?;
            while let Some((_, next)) = self.peek()?.and_then(binary_operator) {
                if next <= precedence {
                    break;
                }
                right = self.binary(right_start, right, precedence + 1)?;
            }
            left = self.node(
                ast::ExprData::Binary(operator, Box::new(left), Box::new(right)),
                start,
            )?;
        }
    }

    fn unary(&mut self) -> R<ast::Expr> {
        let start = self.start()?;
        if let Some(operator) = unary_operator(self.peek()?.ok_or(GiveUp)?) {
            return self.nested(|this| {
                this.bump()?;
                let operator = this.node(operator, start)?;
                let operand = this.unary()?;
                this.node(ast::ExprData::Unary(operator, Box::new(operand)), start)
            });
        }
        let primary = self.primary(start)?;
        self.postfix_rest(start, primary)
    }

    fn primary(&mut self, start: LexerPosition) -> R<ast::Expr> {
        use ast::ExprData as X;
        let token = self.peek()?.ok_or(GiveUp)?;
        if matches!(token, Token::TypeName(_))
            && self.at_struct_name()?
            && !self.type_name_is_type()?
        {
            let name = self.identifier()?;
            return self.node(ast::ExprData::Variable(name), start);
        }
        let token = self.peek()?.ok_or(GiveUp)?;
        if is_type_start(token) {
            let ty = self.type_specifier()?;
            let callee = self.node(ast::FunIdentifierData::TypeSpecifier(Box::new(ty)), start)?;
            return self.call(start, callee);
        }
        let expr = match self.bump()?.1 {
            Token::Identifier(name) => X::Variable(self.node(ast::IdentifierData(name), start)?),
            Token::IntConstant(value) => X::IntConst(value),
            Token::UIntConstant(value) => X::UIntConst(value),
            Token::BoolConstant(value) => X::BoolConst(value),
            Token::FloatConstant(value) => X::FloatConst(value),
            Token::DoubleConstant(value) => X::DoubleConst(value),
            // The parenthesized expression keeps its own span.
            Token::LeftParen => {
                let inner = self.expr()?;
                self.expect(&Token::RightParen)?;
                return Ok(inner);
            }
            _ => return Err(GiveUp),
        };
        self.node(expr, start)
    }

    fn postfix_rest(&mut self, start: LexerPosition, mut expr: ast::Expr) -> R<ast::Expr> {
        use ast::ExprData as X;
        loop {
            expr = match self.peek()? {
                Some(Token::LeftBracket) => {
                    self.bump()?;
                    let index = self.expr()?;
                    self.expect(&Token::RightBracket)?;
                    self.node(X::Bracket(Box::new(expr), Box::new(index)), start)?
                }
                Some(Token::Dot) => {
                    self.bump()?;
                    let field = self.identifier()?;
                    self.node(X::Dot(Box::new(expr), field), start)?
                }
                Some(Token::IncOp) => {
                    self.bump()?;
                    self.node(X::PostInc(Box::new(expr)), start)?
                }
                Some(Token::DecOp) => {
                    self.bump()?;
                    self.node(X::PostDec(Box::new(expr)), start)?
                }
                Some(Token::LeftParen) => {
                    let callee = self.node(ast::FunIdentifierData::Expr(Box::new(expr)), start)?;
                    self.call(start, callee)?
                }
                _ => return Ok(expr),
            };
        }
    }

    /// `( arguments )` after a callee: `(void)` is no argument.
    /// Whether the type name ahead is used as a type in an expression: a
    /// constructor (`S(…)`, `S[2](…)`). Otherwise it names a variable that
    /// hides the struct (`vec4 Name; … = Name;`).
    fn type_name_is_type(&mut self) -> R<bool> {
        Ok(matches!(
            self.peek_second()?,
            Some(Token::LeftParen | Token::LeftBracket)
        ))
    }

    fn call(&mut self, start: LexerPosition, callee: ast::FunIdentifier) -> R<ast::Expr> {
        self.expect(&Token::LeftParen)?;
        let mut arguments = Vec::new();
        if self.at(&Token::Void)? && self.peek_second()? == Some(&Token::RightParen) {
            self.bump()?;
        } else {
            if !self.at(&Token::RightParen)? && !self.at(&Token::Comma)? {
                arguments.push(self.assignment()?);
            }
            while self.eat(&Token::Comma)? {
                arguments.push(self.assignment()?);
            }
        }
        self.expect(&Token::RightParen)?;
        self.node(ast::ExprData::FunCall(callee, tight(arguments)), start)
    }
}
